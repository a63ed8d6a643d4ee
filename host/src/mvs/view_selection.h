// Which views a reference view is matched with, and the depths it searches. On a turntable the
// good partners are the neighbouring stops: they share many sparse points seen at a useful
// triangulation angle. Without shared points (a synthetic or calibrated workspace) the angle
// between the viewing rays to the scene centre decides.
#pragma once

#include <vector>

#include "mvs/view.h"

namespace mvs {

struct SelectionOptions {
  size_t max_sources = 4;
  float min_angle_deg = 3;   // below this the baseline is too short to measure depth
  float max_angle_deg = 45;  // above this the patches look too different
  float best_angle_deg = 15;
};

// Up to max_sources view indices for each view, best first.
std::vector<std::vector<size_t>> select_sources(const Workspace& ws,
                                                const SelectionOptions& options);

struct DepthRange {
  float min = 0, max = 0;
};

// The depths of the sparse points seen in (or projecting into) view `v`, 1st to 99th percentile,
// widened by 20 %; without points, the scene centre's depth +-40 %. Throws std::runtime_error
// when the view looks away from the scene.
DepthRange depth_range(const Workspace& ws, size_t v);

}  // namespace mvs
