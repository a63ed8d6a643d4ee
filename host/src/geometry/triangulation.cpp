#include "geometry/triangulation.h"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>

namespace geometry {

std::optional<Eigen::Vector3d> triangulate(const std::vector<Pose>& poses,
                                           const std::vector<Eigen::Vector2d>& rays) {
  if (poses.size() < 2 || poses.size() != rays.size()) return std::nullopt;
  Eigen::MatrixXd equations(2 * poses.size(), 4);
  for (size_t i = 0; i < poses.size(); ++i) {
    Eigen::Matrix<double, 3, 4> projection;
    projection << poses[i].rotation, poses[i].translation;
    equations.row(2 * i) = rays[i].x() * projection.row(2) - projection.row(0);
    equations.row(2 * i + 1) = rays[i].y() * projection.row(2) - projection.row(1);
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(equations, Eigen::ComputeFullV);
  const Eigen::Vector4d h = svd.matrixV().col(3);
  if (std::abs(h.w()) < 1e-12) return std::nullopt;
  const Eigen::Vector3d point = h.head<3>() / h.w();
  if (!point.allFinite()) return std::nullopt;
  return point;
}

double largest_ray_angle_deg(const Eigen::Vector3d& point,
                             const std::vector<Eigen::Vector3d>& centers) {
  double largest = 0;
  for (size_t i = 0; i < centers.size(); ++i) {
    const Eigen::Vector3d a = (centers[i] - point).normalized();
    for (size_t j = i + 1; j < centers.size(); ++j) {
      const Eigen::Vector3d b = (centers[j] - point).normalized();
      largest = std::max(largest, std::acos(std::clamp(a.dot(b), -1.0, 1.0)));
    }
  }
  return largest * 180.0 / M_PI;
}

}  // namespace geometry
