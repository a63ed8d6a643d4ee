// A simulated scan's true visual hull: the true mesh drawn in each true camera of its
// groundtruth/cameras/, so that a reconstruction's mesh is judged against silhouettes the
// pipeline never saw (its own masks come from the images).
#pragma once

#include <filesystem>
#include <vector>

#include "cloud/point_cloud.h"

namespace dense_test {

// For each of `points` (platter frame, mm), whether at least `min_views` true views see it outside
// the true silhouette grown by `margin_px` pixels. Throws std::runtime_error when the scan has no
// true cameras.
std::vector<bool> outside_true_hull(const std::vector<Eigen::Vector3f>& points,
                                    const std::filesystem::path& scan, int margin_px,
                                    int min_views);

}  // namespace dense_test
