// The geometric-consistency pass: a depth survives when the surface point it gives, seen from a
// source view, lands on that view's own depth for it and projects back to (nearly) the same pixel.
// Depths that no other view confirms are noise, occlusions or background.
#pragma once

#include <vector>

#include "mvs/patch_match.h"
#include "mvs/view.h"

namespace mvs {

struct ConsistencyOptions {
  float max_reprojection_px = 1.5f;
  float max_relative_depth = 0.01f;
  size_t min_views = 1;  // confirming source views needed
};

// Filters maps[v] against maps[s] for each s in sources[v]; returns the filtered maps (depth 0
// and normal 0 where dropped). `maps` holds one photometric map per view of `views`.
std::vector<DepthNormalMap> geometric_filter(const std::vector<View>& views,
                                             const std::vector<DepthNormalMap>& maps,
                                             const std::vector<std::vector<size_t>>& sources,
                                             const ConsistencyOptions& options);

}  // namespace mvs
