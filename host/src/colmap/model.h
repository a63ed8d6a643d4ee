// A sparse model in the project's own types, and COLMAP's model files: the binary format the
// mapper writes (cameras.bin, images.bin, points3D.bin) is read, the text format is written (to
// give COLMAP known poses). Debian's COLMAP ships no library, so the small documented format is
// handled here.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace colmap {

// COLMAP's camera model ids (src/base/camera_models.h).
enum class CameraModel : int {
  kSimplePinhole = 0,  // f, cx, cy
  kPinhole = 1,        // fx, fy, cx, cy
  kSimpleRadial = 2,   // f, cx, cy, k
  kRadial = 3,         // f, cx, cy, k1, k2
  kOpenCv = 4,         // fx, fy, cx, cy, k1, k2, p1, p2
};

// COLMAP's model name ("PINHOLE", ...) and back; throws std::runtime_error for others.
std::string camera_model_name(CameraModel model);
CameraModel camera_model_from_name(const std::string& name);
// Number of parameters of a COLMAP camera model id, including models not projected here; throws
// for an unknown id.
size_t camera_model_param_count(int model_id);

struct Camera {
  uint32_t id = 0;
  CameraModel model = CameraModel::kPinhole;
  uint64_t width = 0, height = 0;
  std::vector<double> params;

  // Pixel position of a point given in this camera's frame (z forward).
  Eigen::Vector2d project(const Eigen::Vector3d& point_in_camera) const;
};

struct Observation {
  Eigen::Vector2d xy;
  uint64_t point3d_id = kNoPoint;  // kNoPoint: not triangulated
  static constexpr uint64_t kNoPoint = static_cast<uint64_t>(-1);
};

struct Image {
  uint32_t id = 0;
  uint32_t camera_id = 0;
  std::string name;
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();  // world to camera
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();         // world to camera
  std::vector<Observation> observations;

  Eigen::Vector3d center() const { return -(rotation.conjugate() * translation); }
};

struct TrackElement {
  uint32_t image_id = 0;
  uint32_t point2d_index = 0;
};

struct Point3D {
  uint64_t id = 0;
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
  uint8_t rgb[3] = {0, 0, 0};
  double error = 0;  // COLMAP's mean reprojection error of the point, pixels
  std::vector<TrackElement> track;
};

struct Model {
  std::map<uint32_t, Camera> cameras;
  std::map<uint32_t, Image> images;
  std::map<uint64_t, Point3D> points;
};

// Reads cameras.bin, images.bin and points3D.bin from `dir`. Throws std::runtime_error naming the
// file when one is missing, truncated or inconsistent.
Model read_binary_model(const std::filesystem::path& dir);

// True when `dir` holds the three binary model files.
bool has_binary_model(const std::filesystem::path& dir);

// Writes cameras.txt, images.txt and points3D.txt into `dir` (created when missing).
void write_text_model(const Model& model, const std::filesystem::path& dir);

}  // namespace colmap
