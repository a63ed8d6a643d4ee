// A camera pose, world to camera (x_cam = R * x_world + t), as COLMAP and Middlebury store it.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace geometry {

struct Pose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  Eigen::Vector3d center() const { return -rotation.transpose() * translation; }
  static Pose from_center(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& center) {
    return {rotation, -rotation * center};
  }
};

// Angle of the rotation a * b^T, in degrees: how far apart two orientations are.
inline double rotation_angle_deg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a * b.transpose()).angle() * 180.0 / M_PI;
}

}  // namespace geometry
