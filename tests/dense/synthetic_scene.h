// A textured sphere seen by cameras on a turntable ring, rendered by ray casting: views with
// known depth and normal at every pixel, for the PatchMatch, stereo_fusion and bench-dense runs.
#pragma once

#include <filesystem>
#include <vector>

#include "mvs/patch_match.h"
#include "mvs/view.h"

namespace dense_test {

struct Sphere {
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  float radius = 0.3f;
};

// A camera at `angle_deg` on a ring of `distance` around the y axis, looking at the origin; focal
// length scaled so the sphere spans about the same share of any image size.
mvs::View ring_view(float angle_deg, float distance, int width, int height, const Sphere& sphere);

// The true depth (0 off the sphere) and camera-frame normal of each pixel of `view`.
mvs::DepthNormalMap true_maps(const mvs::View& view, const Sphere& sphere);

// Writes a COLMAP dense workspace for `views`: images/<name>, sparse/ (text model converted to
// binary with `colmap model_converter`; with_points: sphere points tracked in the views seeing
// them), stereo/{patch-match,fusion}.cfg. Returns false when colmap is not installed.
bool write_workspace(const std::vector<mvs::View>& views, const Sphere& sphere, bool with_points,
                     const std::filesystem::path& root);

}  // namespace dense_test
