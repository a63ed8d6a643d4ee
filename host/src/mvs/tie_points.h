// stereo_fusion only fuses across views that share sparse points (COLMAP's overlap graph). A
// workspace posed from known cameras has none, so tie points are made from the consistent depth
// maps themselves: a grid of pixels per view, each tracked into the source views that confirm it.
#pragma once

#include <filesystem>
#include <vector>

#include "mvs/consistency.h"
#include "mvs/view.h"

namespace mvs {

// Replaces <root>/sparse's model by a text model with tie points added (every `step` pixels).
// Returns the number of points written.
size_t write_tie_points(const Workspace& ws, const std::vector<DepthNormalMap>& maps,
                        const std::vector<std::vector<size_t>>& sources,
                        const ConsistencyOptions& options, int step = 8);

}  // namespace mvs
