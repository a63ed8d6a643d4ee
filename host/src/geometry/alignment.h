// Similarity alignment of a reconstruction to reference poses, and the pose errors that remain:
// how tests and metrics judge a reconstruction against ground truth.
#pragma once

#include <vector>

#include "geometry/pose.h"

namespace geometry {

// x -> scale * rotation * x + translation.
struct Similarity {
  double scale = 1;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  Eigen::Vector3d apply(const Eigen::Vector3d& x) const {
    return scale * rotation * x + translation;
  }
  // The pose seen in the target frame.
  Pose apply(const Pose& pose) const;
};

// Least-squares similarity taking `from` onto `to` (Umeyama, via Eigen). Needs >= 3 points, not
// all on one line; throws std::invalid_argument otherwise.
Similarity align_points(const std::vector<Eigen::Vector3d>& from,
                        const std::vector<Eigen::Vector3d>& to);

struct PoseErrors {
  Similarity alignment;                // estimated frame -> reference frame
  std::vector<double> position_error;  // per pose, reference units
  std::vector<double> rotation_error_deg;
  double max_position_error = 0;
  double max_rotation_error_deg = 0;
  double mean_position_error = 0;
  double mean_rotation_error_deg = 0;
};

// Aligns the estimated camera centres onto the reference ones, then compares each pose.
PoseErrors compare_poses(const std::vector<Pose>& estimated, const std::vector<Pose>& reference);

}  // namespace geometry
