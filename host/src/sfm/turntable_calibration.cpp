#include "sfm/turntable_calibration.h"

#include <Eigen/SVD>

#include <algorithm>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "geometry/ring_fit.h"
#include "util/json_input.h"
#include "util/text_file.h"

namespace sfm {
using colmap::Camera;
using colmap::camera_model_name;
using colmap::CameraModel;
using colmap::Image;
using colmap::Model;
using geometry::fit_ring;
using geometry::Pose;
using geometry::RingFit;
namespace {

using nlohmann::json;

Eigen::Matrix3d rotation_about_z(double degrees) {
  return Eigen::AngleAxisd(degrees * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

// 180° about the optical axis: the image turned upside down.
Eigen::Matrix3d roll(bool upside_down) {
  return upside_down ? Eigen::Vector3d(-1, -1, 1).asDiagonal().toDenseMatrix()
                     : Eigen::Matrix3d::Identity();
}

// The rotation nearest (Frobenius) to the mean of rotations.
Eigen::Matrix3d mean_rotation(const std::vector<Eigen::Matrix3d>& rotations) {
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  for (const Eigen::Matrix3d& r : rotations) sum += r;
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(sum, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d fix = Eigen::Matrix3d::Identity();
  fix(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
  return svd.matrixU() * fix * svd.matrixV().transpose();
}

json matrix_json(const Eigen::Matrix3d& m) {
  json rows = json::array();
  for (int r = 0; r < 3; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2)});
  return rows;
}

// A 3x3 rotation from rows; throws when it is not one.
Eigen::Matrix3d rotation_from_json(const json& rows) {
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m(r, c) = rows.at(r).at(c).get<double>();
  }
  if ((m * m.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-6 || m.determinant() < 0) {
    throw std::runtime_error("a rotation_at_zero is not a rotation matrix");
  }
  return m;
}

// Intrinsics of a COLMAP camera, in the forms a calibration stores.
scanfolder::CameraIntrinsics intrinsics_of(const Camera& camera) {
  scanfolder::CameraIntrinsics intrinsics;
  intrinsics.width = static_cast<int>(camera.width);
  intrinsics.height = static_cast<int>(camera.height);
  const std::vector<double>& p = camera.params;
  switch (camera.model) {
    case CameraModel::kSimplePinhole:
      intrinsics.model = "PINHOLE";
      intrinsics.fx = intrinsics.fy = p[0];
      intrinsics.cx = p[1];
      intrinsics.cy = p[2];
      return intrinsics;
    case CameraModel::kPinhole:
      intrinsics.model = "PINHOLE";
      intrinsics.fx = p[0];
      intrinsics.fy = p[1];
      intrinsics.cx = p[2];
      intrinsics.cy = p[3];
      return intrinsics;
    case CameraModel::kSimpleRadial:
      intrinsics.model = "SIMPLE_RADIAL";
      intrinsics.fx = intrinsics.fy = p[0];
      intrinsics.cx = p[1];
      intrinsics.cy = p[2];
      intrinsics.k1 = p[3];
      return intrinsics;
    default:
      throw std::runtime_error("camera model " + camera_model_name(camera.model) +
                               " cannot be stored in a turntable calibration");
  }
}

// Component-wise median of the sparse points: a point of the object, robust to stray points.
Eigen::Vector3d median_point(const Model& model) {
  Eigen::Vector3d median = Eigen::Vector3d::Zero();
  if (model.points.empty()) return median;
  for (int k = 0; k < 3; ++k) {
    std::vector<double> values;
    for (const auto& [id, point] : model.points) values.push_back(point.xyz[k]);
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    median[k] = values[values.size() / 2];
  }
  return median;
}

}  // namespace

Pose TurntableCalibration::pose_at(double commanded_deg, bool upside_down) const {
  return pose_at_turn(angle_sign * commanded_deg, upside_down);
}

Pose TurntableCalibration::pose_at_turn(double turn_deg, bool upside_down) const {
  const Eigen::Matrix3d turn = rotation_about_z(turn_deg);
  const Eigen::Matrix3d at_zero = !upside_down          ? rotation_at_zero
                                  : upside_down_at_zero ? *upside_down_at_zero
                                                        : roll(true) * rotation_at_zero;
  return Pose::from_center(at_zero * turn.transpose(), turn * Eigen::Vector3d(radius, 0, height));
}

TurntableCalibration calibrate_turntable(const std::vector<Pose>& poses,
                                         const std::vector<double>& commanded_deg,
                                         const std::vector<bool>& upside_down,
                                         const Eigen::Vector3d& object_center,
                                         const scanfolder::CameraIntrinsics& camera,
                                         const std::string& source) {
  if (poses.size() != commanded_deg.size() || poses.size() != upside_down.size()) {
    throw std::invalid_argument("calibration needs one angle and one flag per pose");
  }
  std::vector<Eigen::Vector3d> centers;
  for (const Pose& p : poses) centers.push_back(p.center());
  const RingFit ring = fit_ring(centers, commanded_deg);

  TurntableCalibration cal;
  cal.camera = camera;
  cal.source = source;
  cal.images = static_cast<int>(poses.size());
  cal.radius = ring.radius;
  cal.ring_rms_residual = ring.rms_residual;
  cal.rms_angle_error_deg = ring.rms_angle_error_deg;
  cal.max_abs_angle_error_deg = ring.max_abs_angle_error_deg;
  // Put z on the camera's side of the object; angles about a flipped axis change sign.
  const bool flip = (ring.center - object_center).dot(ring.axis) < 0;
  const Eigen::Vector3d z = flip ? -ring.axis : ring.axis;
  cal.angle_sign = flip ? -ring.angle_sign : ring.angle_sign;
  const Eigen::Vector3d x = ring.reference;
  Eigen::Matrix3d to_turntable;
  to_turntable.row(0) = x;
  to_turntable.row(1) = z.cross(x);
  to_turntable.row(2) = z;
  const Eigen::Vector3d origin = ring.center + (object_center - ring.center).dot(z) * z;
  cal.height = (ring.center - origin).dot(z);

  std::vector<Eigen::Matrix3d> upright, flipped;  // world to camera at angle 0, by group
  for (size_t i = 0; i < poses.size(); ++i) {
    const Eigen::Matrix3d in_turntable = poses[i].rotation * to_turntable.transpose();
    (upside_down[i] ? flipped : upright)
        .push_back(in_turntable * rotation_about_z(cal.angle_sign * commanded_deg[i]));
  }
  if (!flipped.empty()) cal.upside_down_at_zero = mean_rotation(flipped);
  cal.rotation_at_zero =
      upright.empty() ? roll(true) * *cal.upside_down_at_zero : mean_rotation(upright);
  return cal;
}

TurntableCalibration calibrate_from_model(const scanfolder::ScanInput& input, const Model& model,
                                          const std::string& source) {
  if (model.cameras.size() != 1) throw std::runtime_error("the model has more than one camera");
  std::map<std::string, const Image*> by_name;
  for (const auto& [id, image] : model.images) by_name[image.name] = &image;
  std::vector<Pose> poses;
  std::vector<double> angles;
  std::vector<bool> flips;
  for (const scanfolder::Shot& shot : input.shots) {
    const auto found = by_name.find(shot.name);
    if (found == by_name.end() || !shot.commanded_deg) continue;
    poses.push_back({found->second->rotation.toRotationMatrix(), found->second->translation});
    angles.push_back(*shot.commanded_deg);
    flips.push_back(shot.upside_down);
  }
  if (poses.size() < 3) {
    throw std::runtime_error(
        "fewer than 3 registered images have a commanded angle (give "
        "--angles for a plain folder)");
  }
  return calibrate_turntable(poses, angles, flips, median_point(model),
                             intrinsics_of(model.cameras.begin()->second), source);
}

std::filesystem::path calibration_path_for_profile(const std::filesystem::path& profile) {
  std::filesystem::path path = profile;
  return path.replace_extension(".calibration.json");
}

void save_calibration(const TurntableCalibration& cal, const std::filesystem::path& path) {
  json doc = {
      {"format", 1},
      {"what", "scanhost turntable calibration"},
      {"source", cal.source},
      {"images", cal.images},
      {"camera", cal.camera},
      {"ring",
       {{"radius", cal.radius},
        {"height", cal.height},
        {"angle_sign", cal.angle_sign},
        {"rms_residual", cal.ring_rms_residual},
        {"rms_angle_error_deg", cal.rms_angle_error_deg},
        {"max_abs_angle_error_deg", cal.max_abs_angle_error_deg}}},
      {"rotation_at_zero", matrix_json(cal.rotation_at_zero)},
  };
  if (cal.upside_down_at_zero) doc["upside_down_at_zero"] = matrix_json(*cal.upside_down_at_zero);
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  const std::filesystem::path temporary = path.string() + ".tmp";
  {
    std::ofstream out(temporary);
    out << doc.dump(2) << '\n';
    if (!out.flush()) throw std::runtime_error(temporary.string() + ": cannot be written");
  }
  std::filesystem::rename(temporary, path);
}

TurntableCalibration load_calibration(const std::filesystem::path& path) {
  const std::string text = util::read_text(path);
  try {
    const json doc = util::parse_json(text, util::kMaxTextBytes);
    if (doc.at("format").get<int>() != 1) throw std::runtime_error("unsupported format");
    TurntableCalibration cal;
    cal.source = doc.value("source", "");
    cal.images = doc.value("images", 0);
    cal.camera = doc.at("camera").get<scanfolder::CameraIntrinsics>();
    const json& ring = doc.at("ring");
    cal.radius = ring.at("radius").get<double>();
    cal.height = ring.at("height").get<double>();
    cal.angle_sign = ring.at("angle_sign").get<int>();
    cal.ring_rms_residual = ring.value("rms_residual", 0.0);
    cal.rms_angle_error_deg = ring.value("rms_angle_error_deg", 0.0);
    cal.max_abs_angle_error_deg = ring.value("max_abs_angle_error_deg", 0.0);
    cal.rotation_at_zero = rotation_from_json(doc.at("rotation_at_zero"));
    if (doc.contains("upside_down_at_zero")) {
      cal.upside_down_at_zero = rotation_from_json(doc.at("upside_down_at_zero"));
    }
    if (!(cal.radius > 0) || (cal.angle_sign != 1 && cal.angle_sign != -1)) {
      throw std::runtime_error("radius or angle_sign out of range");
    }
    return cal;
  } catch (const std::exception& e) {
    throw std::runtime_error(path.string() + ": not a valid turntable calibration: " + e.what());
  }
}

}  // namespace sfm
