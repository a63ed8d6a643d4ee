#include "geometry/alignment.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <algorithm>
#include <stdexcept>

namespace geometry {

Pose Similarity::apply(const Pose& pose) const {
  return Pose::from_center(pose.rotation * rotation.transpose(), apply(pose.center()));
}

Similarity align_points(const std::vector<Eigen::Vector3d>& from,
                        const std::vector<Eigen::Vector3d>& to) {
  if (from.size() != to.size() || from.size() < 3) {
    throw std::invalid_argument("similarity alignment needs >= 3 matching points");
  }
  Eigen::Matrix3Xd src(3, from.size()), dst(3, to.size());
  for (size_t i = 0; i < from.size(); ++i) {
    src.col(static_cast<Eigen::Index>(i)) = from[i];
    dst.col(static_cast<Eigen::Index>(i)) = to[i];
  }
  // Points on one line leave the rotation about that line free.
  const Eigen::Matrix3Xd centred = src.colwise() - src.rowwise().mean();
  const Eigen::Vector3d spread = Eigen::JacobiSVD<Eigen::Matrix3Xd>(centred).singularValues();
  if (spread(0) <= 0 || spread(1) < 1e-9 * spread(0)) {
    throw std::invalid_argument("similarity alignment: the points lie on one line");
  }
  const Eigen::Matrix4d t = Eigen::umeyama(src, dst, true);
  Similarity s;
  s.scale = t.block<3, 3>(0, 0).col(0).norm();
  s.rotation = t.block<3, 3>(0, 0) / s.scale;
  s.translation = t.block<3, 1>(0, 3);
  return s;
}

PoseErrors compare_poses(const std::vector<Pose>& estimated, const std::vector<Pose>& reference) {
  std::vector<Eigen::Vector3d> from, to;
  for (const Pose& p : estimated) from.push_back(p.center());
  for (const Pose& p : reference) to.push_back(p.center());
  PoseErrors errors;
  errors.alignment = align_points(from, to);
  for (size_t i = 0; i < estimated.size(); ++i) {
    const Pose aligned = errors.alignment.apply(estimated[i]);
    errors.position_error.push_back((aligned.center() - reference[i].center()).norm());
    errors.rotation_error_deg.push_back(
        rotation_angle_deg(aligned.rotation, reference[i].rotation));
  }
  const double n = static_cast<double>(estimated.size());
  for (size_t i = 0; i < estimated.size(); ++i) {
    errors.max_position_error = std::max(errors.max_position_error, errors.position_error[i]);
    errors.max_rotation_error_deg =
        std::max(errors.max_rotation_error_deg, errors.rotation_error_deg[i]);
    errors.mean_position_error += errors.position_error[i] / n;
    errors.mean_rotation_error_deg += errors.rotation_error_deg[i] / n;
  }
  return errors;
}

}  // namespace geometry
