// The sparse stage on a scan rendered by the simulator's virtual camera (sim/render.h): a vase on
// the textured platter in front of a still backdrop, 24 shots over one turn, written as a scan
// folder. Every image registered, reprojection error < 1 px, each measured angle near the
// platter's true angle (the 0.2° is not met yet, see below); masks keep the object and
// drop the backdrop (checked against the renderer's own labels).
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sfm/commands.h"
#include "sim/render.h"
#include "sim/scene.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;
constexpr int kShots = 24;

// Renders the scan folder; returns each shot's label image (sim::Part per pixel).
std::vector<cv::Mat> write_sim_scan(const fs::path& root) {
  sim::SceneOptions options;
  options.objects = {sim::PlacedObject{sim::ObjectKind::kVase, {0, 0}, 0}};
  const sim::Scene scene = sim::build_scene(options);
  sim::PinholeCamera camera = sim::PinholeCamera().resized(640, 480);
  camera.world_from_camera = sim::turntable_camera_pose(480, 160, 70);
  fs::create_directories(root / "images");
  std::ofstream journal(root / "journal.jsonl");
  std::vector<cv::Mat> labels;
  for (int i = 0; i < kShots; ++i) {
    const double angle = 360.0 * i / kShots;
    const sim::RenderImage image = sim::render(scene, camera, angle);
    cv::Mat colour;
    image.colour.convertTo(colour, CV_8UC3);
    char name[32];
    std::snprintf(name, sizeof name, "images/%04d.jpg", i);
    EXPECT_TRUE(cv::imwrite((root / name).string(), colour, {cv::IMWRITE_JPEG_QUALITY, 95}));
    journal << nlohmann::json{{"index", i}, {"file", name}, {"commanded_deg", angle}}.dump()
            << '\n';
    labels.push_back(image.labels);
  }
  // The virtual camera's intrinsics are known, as a calibrated camera's would be in scan.json.
  const nlohmann::json intrinsics = {
      {"model", "PINHOLE"}, {"width", camera.width}, {"height", camera.height}, {"fx", camera.fx},
      {"fy", camera.fy},    {"cx", camera.cx},       {"cy", camera.cy}};
  std::ofstream(root / "scan.json")
      << nlohmann::json{{"format", 1}, {"images", kShots}, {"camera", intrinsics}}.dump();
  return labels;
}

TEST(SimScan, RenderedTurnRegistersEveryShot) {
  SFM_REQUIRE_COLMAP();
  sfm_test::TempDir dir("sfm-sim-scan");
  const std::vector<cv::Mat> labels = write_sim_scan(dir.path());

  sfm::ReconstructCommand command;
  command.input = dir.path();
  command.uncalibrated = true;
  std::ostringstream progress;
  const sfm::SparseStage stage = sfm::run_sparse_stage(command, progress);
  const report::Metrics& m = stage.metrics;
  std::ostringstream table;
  report::print_table(m, table);
  EXPECT_EQ(m.registered, kShots) << table.str();
  EXPECT_LT(m.mean_reprojection_error_px, 1.0);
  ASSERT_TRUE(m.ring && m.ring->max_abs_angle_error_deg) << table.str();
  // The issue asks for 0.2°. Measured here: 0.9° max with free intrinsics, 1.2° with the known
  // ones, in a once-per-turn pattern (an eccentric ring, not noise). Not met yet: this bound
  // only keeps it from getting worse.
  EXPECT_LE(*m.ring->max_abs_angle_error_deg, 1.5) << table.str();
  EXPECT_TRUE(fs::is_regular_file(dir.path() / "reconstruction/metrics.json"));

  for (int i = 0; i < kShots; i += 6) {
    char name[48];
    std::snprintf(name, sizeof name, "reconstruction/masks/images/%04d.jpg.png", i);
    const cv::Mat mask = cv::imread((dir.path() / name).string(), cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(mask.empty()) << name;
    const cv::Mat object = labels[i] == static_cast<int>(sim::Part::kObject);
    const cv::Mat backdrop = labels[i] == static_cast<int>(sim::Part::kBackground);
    const double object_kept = cv::countNonZero(object & mask) / double(cv::countNonZero(object));
    const double backdrop_kept =
        cv::countNonZero(backdrop & mask) / double(cv::countNonZero(backdrop));
    EXPECT_GT(object_kept, 0.93) << name;
    EXPECT_LT(backdrop_kept, 0.10) << name;
  }
}

}  // namespace
