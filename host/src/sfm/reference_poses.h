// Reference camera poses and intrinsics, in Middlebury's *_par.txt form: a count, then per view
// "name k11..k33 r11..r33 t1 t2 t3", projection K [R | t], world to camera.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "geometry/pose.h"
#include "scanfolder/scan_input.h"

namespace sfm {

struct ReferenceView {
  std::string name;
  Eigen::Matrix3d k = Eigen::Matrix3d::Identity();
  geometry::Pose pose;
};

// Parses the file's text; `source` names it in errors. Throws std::runtime_error.
std::vector<ReferenceView> parse_reference_views(const std::string& text,
                                                 const std::string& source);
std::vector<ReferenceView> read_reference_views(const std::filesystem::path& path);

// PINHOLE intrinsics from a view's K, for an image of the given size.
scanfolder::CameraIntrinsics intrinsics_from_k(const Eigen::Matrix3d& k, int width, int height);

}  // namespace sfm
