// The turntable ring: the circle that the camera centres of a scan lie on, seen from the object.
// The plane comes from an SVD of the centres, the circle from an algebraic fit refined by
// Gauss-Newton on the geometric distance (a 3-parameter fit; no library needed).
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

namespace geometry {

struct RingFit {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // centre of the circle
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   // unit normal of the ring's plane
  // Unit vector in the plane from which angles are measured: towards commanded angle 0 when the
  // commanded angles are known.
  Eigen::Vector3d reference = Eigen::Vector3d::UnitX();
  double radius = 0;
  double rms_residual = 0;  // RMS 3-D distance of the centres from the circle
  // Measured angle = angle_sign * commanded angle (+ the per-shot error); +1 or -1.
  int angle_sign = 1;
  std::vector<double> measured_deg;     // each centre's angle about `axis` from `reference`
  std::vector<double> angle_error_deg;  // measured - angle_sign * commanded, in (-180, 180]
  double rms_angle_error_deg = 0;
  double max_abs_angle_error_deg = 0;

  // Angle of a point about the axis, from `reference`, counter-clockwise about `axis`, degrees.
  double angle_of(const Eigen::Vector3d& point) const;
};

// Fits the ring through >= 3 camera centres; with commanded angles (one per centre), also the
// direction of turning, the angle origin and each shot's angle error. Throws
// std::invalid_argument for fewer than 3 centres or centres on one line.
RingFit fit_ring(const std::vector<Eigen::Vector3d>& centers,
                 const std::optional<std::vector<double>>& commanded_deg = std::nullopt);

// Wraps an angle into (-180, 180].
double wrap_deg(double angle_deg);

}  // namespace geometry
