#include "report/report_data.h"

#include <map>
#include <stdexcept>

#include "cloud/ply.h"
#include "colmap/model.h"
#include "mesh/mesh_export.h"
#include "scanfolder/scan_input.h"
#include "util/json_input.h"
#include "util/text_file.h"

namespace report {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::optional<double> number_at(const json& object, const char* key) {
  if (!object.is_object() || !object.contains(key) || !object[key].is_number()) return std::nullopt;
  return object[key].get<double>();
}

std::optional<Frame> frame_of(const json& metrics) {
  if (!metrics.is_object() || !metrics.contains("dense")) return std::nullopt;
  const json& dense = metrics["dense"];
  if (!dense.is_object() || !dense.contains("frame")) return std::nullopt;
  const json& f = dense["frame"];
  Frame frame;
  for (int i = 0; i < 3; ++i) {
    frame.origin[i] = f.at("origin").at(i).get<double>();
    for (int j = 0; j < 3; ++j) frame.rotation(i, j) = f.at("rotation").at(i).at(j).get<double>();
  }
  frame.unit_mm = f.at("unit_mm").get<double>();
  if (!(frame.unit_mm > 0)) throw std::runtime_error("dense.frame.unit_mm is not positive");
  return frame;
}

// The shots in capture order: a scan folder's journal, else the images of the plain folder.
void read_shots(ReportData& data) {
  if (data.is_scan_folder) {
    for (const scanfolder::JournalEntry& entry : scanfolder::read_journal(data.input)) {
      Shot shot;
      shot.name = entry.record.file;
      shot.image = data.input / entry.record.file;
      shot.commanded_deg = entry.record.commanded_deg;
      shot.record = entry.record;
      data.shots.push_back(std::move(shot));
    }
  } else {
    for (const scanfolder::Shot& s : scanfolder::read_image_folder(data.input).shots) {
      Shot shot;
      shot.name = s.name;
      shot.image = data.input / s.name;
      data.shots.push_back(std::move(shot));
    }
  }
  std::map<std::string, const json*> figures;
  if (data.metrics.is_object() && data.metrics.contains("shots")) {
    for (const json& s : data.metrics["shots"]) figures[s.value("name", std::string())] = &s;
  }
  for (Shot& shot : data.shots) {
    const fs::path mask = data.workspace / "masks" / (shot.name + ".png");
    if (fs::is_regular_file(mask)) shot.mask = mask;
    const auto found = figures.find(shot.name);
    if (found == figures.end()) continue;
    const json& s = *found->second;
    shot.registered = s.value("registered", false);
    if (!shot.commanded_deg) shot.commanded_deg = number_at(s, "commanded_deg");
    shot.measured_deg = number_at(s, "measured_deg");
    shot.angle_error_deg = number_at(s, "angle_error_deg");
  }
}

void read_model(ReportData& data) {
  const fs::path dir = data.workspace / "sparse";
  if (!colmap::has_binary_model(dir)) return;
  const colmap::Model model = colmap::read_binary_model(dir);
  const Eigen::Matrix3d to_frame = data.frame ? data.frame->rotation : Eigen::Matrix3d::Identity();
  for (const auto& [id, image] : model.images) {
    const colmap::Camera& camera = model.cameras.at(image.camera_id);
    ViewPose view;
    view.name = image.name;
    const Eigen::Vector3d center = image.center();
    view.center = data.frame ? data.frame->to_frame(center) : center;
    view.camera_to_world = to_frame * image.rotation.conjugate().toRotationMatrix();
    const Eigen::Vector2d corner = camera.project(Eigen::Vector3d(0, 0, 1));  // principal point
    const Eigen::Vector2d unit = camera.project(Eigen::Vector3d(1, 1, 1)) - corner;
    if (unit.x() > 0 && unit.y() > 0) {
      view.half_width = 0.5 * double(camera.width) / unit.x();
      view.half_height = 0.5 * double(camera.height) / unit.y();
    }
    data.views.push_back(view);
    for (const colmap::Observation& o : image.observations) {
      if (o.point3d_id == colmap::Observation::kNoPoint) continue;
      const auto point = model.points.find(o.point3d_id);
      if (point == model.points.end()) continue;
      const Eigen::Vector3d in_camera = image.rotation * point->second.xyz + image.translation;
      if (in_camera.z() <= 0) continue;
      data.reprojection_errors.push_back((camera.project(in_camera) - o.xy).norm());
    }
  }
  for (const auto& [id, point] : model.points) {
    data.track_lengths.push_back(static_cast<int>(point.track.size()));
    const Eigen::Vector3d p = data.frame ? data.frame->to_frame(point.xyz) : point.xyz;
    data.sparse_points.points.push_back(p.cast<float>());
    data.sparse_points.colors.push_back({point.rgb[0], point.rgb[1], point.rgb[2]});
  }
}

void read_cloud(ReportData& data) {
  const fs::path path = data.workspace / "cloud.ply";
  if (!fs::is_regular_file(path)) return;
  cloud::PointCloud points = cloud::read_ply_cloud(path);
  if (data.frame) {
    for (Eigen::Vector3f& p : points.points)
      p = data.frame->to_frame(p.cast<double>()).cast<float>();
  }
  points.normals.clear();
  data.cloud = std::move(points);
}

// Runs one reader; what it throws becomes a problem named after `what`.
template <class Reader>
void attempt(ReportData& data, const std::string& what, Reader reader) {
  try {
    reader();
  } catch (const std::exception& e) {
    data.problems.push_back(what + ": " + e.what());
  }
}

}  // namespace

ReportData read_report_data(const fs::path& input, const fs::path& workspace) {
  if (!fs::is_directory(workspace)) {
    throw std::runtime_error(workspace.string() + " is not a folder: nothing was reconstructed");
  }
  ReportData data;
  data.input = input;
  data.workspace = workspace;
  data.is_scan_folder = fs::is_regular_file(input / "scan.json");
  if (data.is_scan_folder) {
    attempt(data, "scan.json", [&] { data.manifest = scanfolder::read_manifest(input); });
  }
  const fs::path metrics = workspace / "metrics.json";
  if (fs::is_regular_file(metrics)) {
    attempt(data, "metrics.json", [&] {
      data.metrics = util::parse_json(util::read_text(metrics), util::kMaxTextBytes);
      data.frame = frame_of(data.metrics);
    });
  }
  if (data.frame) data.units = "mm";
  // The shots are the report's backbone: without them there is nothing to report on.
  read_shots(data);
  attempt(data, "the sparse model", [&] { read_model(data); });
  attempt(data, "cloud.ply", [&] { read_cloud(data); });
  const fs::path glb = workspace / "mesh.glb";
  if (fs::is_regular_file(glb)) {
    attempt(data, "mesh.glb", [&] {
      data.glb = util::read_text(glb, util::kMaxImageBytes);
      data.mesh = mesh::read_mesh(glb, data.frame ? 0.001 : 1.0);
    });
    // A textured mesh.glb has no vertex colours; the print mesh (mesh.ply) has them.
    const fs::path ply = workspace / "mesh.ply";
    if (data.mesh && data.mesh->colors.empty() && fs::is_regular_file(ply)) {
      attempt(data, "mesh.ply", [&] { data.mesh = mesh::read_mesh(ply); });
    }
  }
  return data;
}

}  // namespace report
