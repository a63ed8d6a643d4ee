#include "geometry/ring_fit.h"

#include <Eigen/Dense>
#include <Eigen/SVD>

#include <cmath>
#include <stdexcept>

namespace geometry {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;

// Circle through 2-D points: algebraic (Kasa) fit, then Gauss-Newton on the distances.
Eigen::Vector3d fit_circle_2d(const std::vector<Eigen::Vector2d>& points) {
  const Eigen::Index n = static_cast<Eigen::Index>(points.size());
  Eigen::MatrixXd a(n, 3);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector2d& p = points[static_cast<size_t>(i)];
    a.row(i) << p.x(), p.y(), 1.0;
    b(i) = -p.squaredNorm();
  }
  const Eigen::Vector3d abc = a.colPivHouseholderQr().solve(b);
  Eigen::Vector2d c(-abc(0) / 2, -abc(1) / 2);
  double r = std::sqrt(std::max(c.squaredNorm() - abc(2), 0.0));
  for (int iteration = 0; iteration < 20; ++iteration) {
    Eigen::MatrixXd j(n, 3);
    Eigen::VectorXd residual(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const Eigen::Vector2d d = points[static_cast<size_t>(i)] - c;
      const double dist = std::max(d.norm(), 1e-12);
      residual(i) = dist - r;
      j.row(i) << -d.x() / dist, -d.y() / dist, -1.0;
    }
    const Eigen::Vector3d step = j.colPivHouseholderQr().solve(-residual);
    c += step.head<2>();
    r += step(2);
    if (step.norm() < 1e-12 * std::max(r, 1.0)) break;
  }
  return {c.x(), c.y(), std::fabs(r)};
}

// Circular mean of angles in degrees.
double circular_mean_deg(const std::vector<double>& angles) {
  double s = 0, c = 0;
  for (double a : angles) {
    s += std::sin(a / kDegPerRad);
    c += std::cos(a / kDegPerRad);
  }
  return std::atan2(s, c) * kDegPerRad;
}

}  // namespace

double wrap_deg(double angle_deg) {
  double a = std::fmod(angle_deg, 360.0);
  if (a <= -180.0) a += 360.0;
  if (a > 180.0) a -= 360.0;
  return a;
}

double RingFit::angle_of(const Eigen::Vector3d& point) const {
  const Eigen::Vector3d d = point - center;
  const Eigen::Vector3d side = axis.cross(reference);
  return std::atan2(d.dot(side), d.dot(reference)) * kDegPerRad;
}

RingFit fit_ring(const std::vector<Eigen::Vector3d>& centers,
                 const std::optional<std::vector<double>>& commanded_deg) {
  if (centers.size() < 3) throw std::invalid_argument("a ring fit needs >= 3 camera centres");
  if (commanded_deg && commanded_deg->size() != centers.size()) {
    throw std::invalid_argument("a ring fit needs one commanded angle per camera centre");
  }
  Eigen::Matrix3Xd points(3, centers.size());
  for (size_t i = 0; i < centers.size(); ++i) points.col(static_cast<Eigen::Index>(i)) = centers[i];
  const Eigen::Vector3d mean = points.rowwise().mean();
  const Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(points.colwise() - mean, Eigen::ComputeFullU);
  const Eigen::Vector3d spread = svd.singularValues();
  if (spread(0) <= 0 || spread(1) < 1e-9 * spread(0)) {
    throw std::invalid_argument("a ring fit needs camera centres that are not on one line");
  }
  const Eigen::Vector3d u = svd.matrixU().col(0), v = svd.matrixU().col(1);

  std::vector<Eigen::Vector2d> in_plane;
  for (const Eigen::Vector3d& p : centers)
    in_plane.emplace_back((p - mean).dot(u), (p - mean).dot(v));
  const Eigen::Vector3d circle = fit_circle_2d(in_plane);

  RingFit fit;
  fit.center = mean + circle.x() * u + circle.y() * v;
  fit.axis = u.cross(v).normalized();
  fit.reference = u;
  fit.radius = circle.z();
  double squared = 0;
  for (const Eigen::Vector3d& p : centers) {
    const Eigen::Vector3d d = p - fit.center;
    const double height = d.dot(fit.axis);
    const double radial = (d - height * fit.axis).norm() - fit.radius;
    squared += height * height + radial * radial;
  }
  fit.rms_residual = std::sqrt(squared / centers.size());

  if (commanded_deg) {
    // Pick the turning direction that explains the angles best, then put angle 0 at the
    // circular mean offset.
    double best_spread = INFINITY;
    double best_offset = 0;
    for (int sign : {1, -1}) {
      std::vector<double> offsets;
      for (size_t i = 0; i < centers.size(); ++i) {
        offsets.push_back(fit.angle_of(centers[i]) - sign * (*commanded_deg)[i]);
      }
      const double offset = circular_mean_deg(offsets);
      double spread_sq = 0;
      for (double o : offsets) spread_sq += std::pow(wrap_deg(o - offset), 2);
      if (spread_sq < best_spread) {
        best_spread = spread_sq;
        best_offset = offset;
        fit.angle_sign = sign;
      }
    }
    fit.reference = Eigen::AngleAxisd(best_offset / kDegPerRad, fit.axis) * fit.reference;
  }
  double error_sq = 0;
  for (size_t i = 0; i < centers.size(); ++i) {
    fit.measured_deg.push_back(fit.angle_of(centers[i]));
    if (!commanded_deg) continue;
    const double error = wrap_deg(fit.measured_deg.back() - fit.angle_sign * (*commanded_deg)[i]);
    fit.angle_error_deg.push_back(error);
    error_sq += error * error;
    fit.max_abs_angle_error_deg = std::max(fit.max_abs_angle_error_deg, std::fabs(error));
  }
  if (commanded_deg) fit.rms_angle_error_deg = std::sqrt(error_sq / centers.size());
  return fit;
}

}  // namespace geometry
