#include "sim/ground_truth.h"

#include <fstream>
#include <stdexcept>

#include "sim/scene_ply.h"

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
  return {
      {"format", kGroundTruthFormat},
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

}  // namespace sim
