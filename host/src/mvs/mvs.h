// The whole CPU MVS over an undistorted workspace: neighbour choice, PatchMatch per view, the
// geometric-consistency pass, and depth/normal maps in COLMAP's layout for stereo_fusion:
// stereo/{depth,normal}_maps/<image>.{photometric,geometric}.bin.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "mvs/consistency.h"
#include "mvs/patch_match.h"
#include "mvs/platter_region.h"
#include "mvs/view_selection.h"

namespace mvs {

struct MvsOptions {
  PatchMatchOptions patch_match;
  SelectionOptions selection;
  ConsistencyOptions consistency;
  std::optional<PlatterRegion> platter;  // pixels that see only it are not matched
};

struct MvsSummary {
  size_t views = 0;
  double seconds = 0;
  double seconds_per_view = 0;  // PatchMatch only
  size_t depth_pixels = 0;      // after the geometric pass, over all views
  size_t platter_pixels = 0;    // left to the platter's plane, over all views
};

using Progress = std::function<void(const std::string&)>;

// Runs on <dense_root> (images/, sparse/, optional masks/). Throws std::runtime_error with a
// message for the user when the workspace is missing or unusable.
MvsSummary run_mvs(const std::filesystem::path& dense_root, const MvsOptions& options,
                   const Progress& progress);

}  // namespace mvs
