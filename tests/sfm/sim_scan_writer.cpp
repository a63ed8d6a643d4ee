#include "sim_scan_writer.h"

#include <opencv2/imgcodecs.hpp>

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "sim/capture_truth.h"
#include "sim/render.h"
#include "sim/scene.h"

namespace sfm_test {
namespace {

constexpr double kCameraDistanceMm = 480, kCameraHeightMm = 160, kAimHeightMm = 70;

}  // namespace

SimScan write_sim_scan(const std::filesystem::path& root, const SimScanOptions& scan_options) {
  const int shots = scan_options.shots;
  sim::SceneOptions options;
  options.objects = {sim::PlacedObject{scan_options.object, {0, 0}, 0, scan_options.object_scale}};
  options.bunny_ply = scan_options.bunny_ply;
  options.platter_tilt_deg = scan_options.platter_tilt_deg;
  options.printed_platter = scan_options.printed_platter;
  const sim::Scene scene = sim::build_scene(options);
  const std::filesystem::path truth_dir = root / "groundtruth";
  if (scan_options.ground_truth) {
    std::filesystem::create_directories(truth_dir / "cameras");
    sim::write_object_mesh(scene, truth_dir / "object.ply");
  }
  sim::PinholeCamera camera =
      sim::PinholeCamera().resized(scan_options.width, scan_options.width * 3 / 4);
  camera.world_from_camera =
      sim::turntable_camera_pose(kCameraDistanceMm, kCameraHeightMm, kAimHeightMm);
  std::filesystem::create_directories(root / "images");
  std::ofstream journal(root / "journal.jsonl");
  SimScan scan;
  scan.camera.model = "PINHOLE";
  scan.camera.width = camera.width;
  scan.camera.height = camera.height;
  scan.camera.fx = camera.fx;
  scan.camera.fy = camera.fy;
  scan.camera.cx = camera.cx;
  scan.camera.cy = camera.cy;
  for (int i = 0; i < shots; ++i) {
    const double angle = 360.0 * i / shots;
    const sim::RenderImage image = sim::render(scene, camera, angle);
    cv::Mat colour;
    image.colour.convertTo(colour, CV_8UC3);
    char name[32];
    std::snprintf(name, sizeof name, "images/%04d.jpg", i);
    if (!cv::imwrite((root / name).string(), colour, {cv::IMWRITE_JPEG_QUALITY, 95})) {
      throw std::runtime_error((root / name).string() + ": cannot be written");
    }
    journal << nlohmann::json{{"index", i}, {"file", name}, {"commanded_deg", angle}}.dump()
            << '\n';
    if (scan_options.ground_truth) {
      sim::Exposure still;
      still.angle_start_deg = still.angle_mid_deg = still.angle_end_deg = angle;
      char record[32];
      std::snprintf(record, sizeof record, "%04d.json", i);
      sim::write_json_file(sim::ground_truth_json(camera, still), truth_dir / "cameras" / record);
    }
    const Eigen::Isometry3d pose = sim::camera_from_platter(camera, angle);
    scan.labels.push_back(image.labels);
    scan.angles_deg.push_back(angle);
    scan.poses.push_back({pose.linear(), pose.translation()});
  }
  std::ofstream par(root / "truth_par.txt");
  par.precision(17);
  par << shots << '\n';
  for (int i = 0; i < shots; ++i) {
    const Eigen::Matrix3d& r = scan.poses[i].rotation;
    const Eigen::Vector3d& t = scan.poses[i].translation;
    char name[32];
    std::snprintf(name, sizeof name, "%04d.jpg", i);
    par << name << ' ' << camera.fx << " 0 " << camera.cx << " 0 " << camera.fy << ' ' << camera.cy
        << " 0 0 1";
    for (int k = 0; k < 9; ++k) par << ' ' << r(k / 3, k % 3);
    par << ' ' << t.x() << ' ' << t.y() << ' ' << t.z() << '\n';
  }
  if (!par.flush()) throw std::runtime_error((root / "truth_par.txt").string() + ": failed");
  // The machine as `scanhost scan` records it: the platter cut finds the platter from this.
  const nlohmann::json machine = {{"camera_distance_mm", kCameraDistanceMm},
                                  {"camera_height_mm", kCameraHeightMm},
                                  {"camera_aim_height_mm", kAimHeightMm},
                                  {"platter_diameter_mm", options.platter_diameter_mm}};
  std::ofstream(root / "scan.json") << nlohmann::json{
      {"format", 2},
      {"images", shots},
      {"intrinsics", scan.camera},
      {"machine_profile", machine}}.dump();
  if (!journal.flush()) throw std::runtime_error((root / "journal.jsonl").string() + ": failed");
  return scan;
}

}  // namespace sfm_test
