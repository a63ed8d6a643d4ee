#include "sim/capture_truth.h"

#include <openssl/evp.h>

#include <opencv2/imgcodecs.hpp>

#include <fstream>
#include <stdexcept>

#include "sim/scene_ply.h"
#include "util/json_input.h"
#include "util/text_file.h"

namespace sim {

nlohmann::json intrinsics_json(const PinholeCamera& c) {
  return {{"model", "PINHOLE"}, {"width", c.width}, {"height", c.height}, {"fx", c.fx},
          {"fy", c.fy},         {"cx", c.cx},       {"cy", c.cy}};
}

nlohmann::json isometry_json(const Eigen::Isometry3d& t) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) {
    rows.push_back({t(r, 0), t(r, 1), t(r, 2), t(r, 3)});
  }
  return rows;
}

Eigen::Isometry3d isometry_from_json(const nlohmann::json& j) {
  if (!j.is_array() || j.size() != 4) throw std::invalid_argument("a transform needs 4 rows");
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r) {
    if (!j[r].is_array() || j[r].size() != 4) {
      throw std::invalid_argument("a transform row needs 4 numbers");
    }
    for (int c = 0; c < 4; ++c) {
      if (!j[r][c].is_number()) throw std::invalid_argument("a transform holds numbers only");
      m(r, c) = j[r][c].get<double>();
    }
  }
  Eigen::Isometry3d t;
  t.matrix() = m;
  return t;
}

nlohmann::json ground_truth_json(const PinholeCamera& camera, const Exposure& e) {
  const Eigen::Isometry3d cam_from_platter = camera_from_platter(camera, e.angle_mid_deg);
  const Eigen::Quaterniond q(cam_from_platter.linear());
  const Eigen::Vector3d t = cam_from_platter.translation();
  const Eigen::Matrix3d r = cam_from_platter.linear();
  const Eigen::Vector3d centre = -r.transpose() * t;  // the camera centre in the platter frame
  return {
      {"format", scanfolder::kGroundTruthFormat},
      {"units", "mm, degrees, seconds"},
      {"trigger_s", e.trigger_s},
      {"exposure_start_s", e.start_s},
      {"exposure_end_s", e.end_s},
      {"platter_angle_deg", e.angle_mid_deg},
      {"platter_angle_start_deg", e.angle_start_deg},
      {"platter_angle_end_deg", e.angle_end_deg},
      {"blur_samples", e.samples},
      {"camera", intrinsics_json(camera)},
      {"world_from_camera", isometry_json(camera.world_from_camera)},
      {"camera_from_platter", isometry_json(cam_from_platter)},
      {"colmap_pose", {{"qvec", {q.w(), q.x(), q.y(), q.z()}}, {"tvec", {t.x(), t.y(), t.z()}}}},
      {"R",
       {{r(0, 0), r(0, 1), r(0, 2)}, {r(1, 0), r(1, 1), r(1, 2)}, {r(2, 0), r(2, 1), r(2, 2)}}},
      {"t", {t.x(), t.y(), t.z()}},
      {"centre_platter", {centre.x(), centre.y(), centre.z()}},
  };
}

void write_json_file(const nlohmann::json& j, const std::filesystem::path& path) {
  std::ofstream out(path);
  out << j.dump(2) << '\n';
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

void write_object_mesh(const Scene& scene, const std::filesystem::path& path) {
  write_ply_mesh(scene.object_mesh(), path);
}

std::string encode_mask_base64(const cv::Mat& mask) {
  std::vector<uint8_t> png;
  if (!cv::imencode(".png", mask, png)) throw std::runtime_error("PNG encoding of a mask failed");
  std::string text(4 * ((png.size() + 2) / 3) + 1, '\0');
  const int n = EVP_EncodeBlock(reinterpret_cast<unsigned char*>(text.data()), png.data(),
                                static_cast<int>(png.size()));
  text.resize(static_cast<size_t>(n));
  return text;
}

cv::Mat decode_mask_base64(const std::string& text) {
  if (text.empty() || text.size() % 4 != 0) throw std::invalid_argument("mask: not base64");
  std::vector<uint8_t> png(text.size() / 4 * 3);
  const int n = EVP_DecodeBlock(png.data(), reinterpret_cast<const unsigned char*>(text.data()),
                                static_cast<int>(text.size()));
  if (n < 0) throw std::invalid_argument("mask: not base64");
  // EVP_DecodeBlock counts the padding as data bytes; PNG decoding ignores the extra zeros.
  png.resize(static_cast<size_t>(n));
  cv::Mat mask = cv::imdecode(png, cv::IMREAD_GRAYSCALE);
  if (mask.empty()) throw std::invalid_argument("mask: not a PNG image");
  return mask;
}

void store_ground_truth(const std::filesystem::path& dir, const std::string& stem,
                        const std::map<std::string, std::string>& metadata) {
  const auto record = metadata.find("groundtruth");
  const auto mask = metadata.find("mask_png_base64");
  if (record == metadata.end() || mask == metadata.end()) {
    throw std::runtime_error("capture " + stem + ": the camera sent no ground truth");
  }
  nlohmann::json j;
  try {
    j = util::parse_json(record->second, util::kMaxTextBytes);
  } catch (const util::JsonInputError&) {
    // answered below as unreadable
  }
  if (!j.is_object() || j.value("format", 0) != scanfolder::kGroundTruthFormat) {
    throw std::runtime_error("capture " + stem + ": unreadable ground truth record");
  }
  std::vector<uint8_t> png;
  try {
    if (!cv::imencode(".png", decode_mask_base64(mask->second), png)) {
      throw std::invalid_argument("mask: PNG encoding failed");
    }
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error("capture " + stem + ": " + e.what());
  }
  scanfolder::write_capture_truth(dir, stem, j, png);
}

}  // namespace sim
