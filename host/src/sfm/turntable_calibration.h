// The turntable calibration: where the camera sits relative to the rotation axis, and its
// intrinsics. Fitted once from a good scan (or reference poses), stored as JSON, and used to pose
// later scans from their commanded angles.
//
// Turntable frame: z along the rotation axis, on the camera's side (height >= 0); x towards the
// camera at commanded angle 0; origin on the axis, level with the object's centre. Lengths are in
// the units of what it was fitted from (arbitrary for a structure-from-motion model).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "colmap/model.h"
#include "geometry/pose.h"
#include "scanfolder/scan_input.h"

namespace sfm {

struct TurntableCalibration {
  scanfolder::CameraIntrinsics camera;
  double radius = 0;   // camera centre's distance from the axis
  double height = 0;   // camera centre above the origin, along z
  int angle_sign = 1;  // the camera's angle about z is angle_sign * commanded angle
  Eigen::Matrix3d rotation_at_zero = Eigen::Matrix3d::Identity();  // world to camera, angle 0
  // The same for shots taken upside down, when it was fitted from some: Middlebury's gantry turns
  // the object over, which is a 180° roll of the camera only approximately.
  std::optional<Eigen::Matrix3d> upside_down_at_zero;
  double ring_rms_residual = 0;    // of the centres it was fitted from, from the ring
  double rms_angle_error_deg = 0;  // of those centres, against their commanded angles
  double max_abs_angle_error_deg = 0;
  int images = 0;      // how many posed shots it was fitted from
  std::string source;  // what it was fitted from

  // The camera's pose in the turntable frame at a commanded angle; upside_down turns the camera
  // 180° about its optical axis.
  geometry::Pose pose_at(double commanded_deg, bool upside_down = false) const;
  // The same at the camera's own angle about z (angle_sign * commanded when the platter went
  // where it was sent; the turntable adjustment measures it).
  geometry::Pose pose_at_turn(double turn_deg, bool upside_down = false) const;
};

// Fits the calibration from >= 3 posed shots (poses world to camera, one commanded angle and one
// upside-down flag per pose). `object_center` is any point of the object near the axis (the
// median of the sparse points; the world origin for reference poses). Throws
// std::invalid_argument when the poses do not make a ring.
TurntableCalibration calibrate_turntable(const std::vector<geometry::Pose>& poses,
                                         const std::vector<double>& commanded_deg,
                                         const std::vector<bool>& upside_down,
                                         const Eigen::Vector3d& object_center,
                                         const scanfolder::CameraIntrinsics& camera,
                                         const std::string& source);

// The calibration of a structure-from-motion model: its registered shots with commanded angles,
// the median of its points as the object's centre, its camera. Throws std::runtime_error for
// fewer than 3 such shots or a camera model a calibration cannot hold, std::invalid_argument
// when the centres make no ring.
TurntableCalibration calibrate_from_model(const scanfolder::ScanInput& input,
                                          const colmap::Model& model, const std::string& source);

// Centres further off their ring than this share of its radius are not a turntable ring.
constexpr double kMaxRingResidualRatio = 0.05;

// Where a machine's calibration is stored: beside its profile, <profile stem>.calibration.json
// (mechanics/profile/turntable.toml: mechanics/profile/turntable.calibration.json).
std::filesystem::path calibration_path_for_profile(const std::filesystem::path& profile);

// Writes atomically (temporary file, then rename), creating the folder. Throws on failure.
void save_calibration(const TurntableCalibration& calibration, const std::filesystem::path& path);

// Reads and validates; throws std::runtime_error naming the file and the problem.
TurntableCalibration load_calibration(const std::filesystem::path& path);

}  // namespace sfm
