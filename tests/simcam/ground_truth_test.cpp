// Ground truth: the per-capture record, the mask carried as base64 PNG, the groundtruth/ folder
// written from a frame's metadata, and the object mesh as PLY in the platter frame.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "profile/machine_profile.h"
#include "sim/capture_truth.h"
#include "sim/render_camera.h"
#include "sim/scene_ply.h"
#include "simcam_scene.h"

namespace {

std::filesystem::path temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("simcam_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(GroundTruth, RecordHoldsThePoseThatProjectsPlatterPoints) {
  const sim::PinholeCamera cam = simcam_test::test_camera();
  sim::Exposure e;
  e.angle_mid_deg = 63;
  const nlohmann::json j = sim::ground_truth_json(cam, e);
  EXPECT_EQ(j["platter_angle_deg"].get<double>(), 63);
  EXPECT_EQ(j["camera"]["model"], "PINHOLE");
  EXPECT_EQ(j["camera"]["width"], 640);
  // x_camera = R · x_platter + t, and the centre is -Rᵀ t: both must agree with the projection.
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) r(i, k) = j["R"][i][k].get<double>();
  }
  const Eigen::Vector3d t(j["t"][0].get<double>(), j["t"][1].get<double>(),
                          j["t"][2].get<double>());
  const Eigen::Vector3d centre(j["centre_platter"][0].get<double>(),
                               j["centre_platter"][1].get<double>(),
                               j["centre_platter"][2].get<double>());
  EXPECT_LT((centre + r.transpose() * t).norm(), 1e-9);
  EXPECT_NEAR(centre.head<2>().norm(), 450, 1e-6) << "the profile's camera distance";
  EXPECT_NEAR(centre.z(), 120, 1e-6) << "the profile's camera height";
  const Eigen::Vector3d p(30, -20, 55);
  const Eigen::Vector3d pc = r * p + t;
  Eigen::Vector2d expected;
  ASSERT_TRUE(sim::project_platter_point(cam, 63, p, &expected));
  EXPECT_LT((cam.project(pc) - expected).norm(), 1e-9);
  const Eigen::Isometry3d back = sim::isometry_from_json(j["camera_from_platter"]);
  EXPECT_LT((back.linear() - r).norm(), 1e-12);
}

TEST(GroundTruth, MaskSurvivesBase64) {
  cv::Mat mask(120, 160, CV_8UC1, cv::Scalar(0));
  cv::circle(mask, {80, 60}, 30, cv::Scalar(255), cv::FILLED);
  const cv::Mat back = sim::decode_mask_base64(sim::encode_mask_base64(mask));
  EXPECT_EQ(cv::countNonZero(back != mask), 0);
  EXPECT_THROW(sim::decode_mask_base64("not base64!"), std::invalid_argument);
  EXPECT_THROW(sim::decode_mask_base64("QUJDRA=="), std::invalid_argument);  // "ABCD", no PNG
}

TEST(GroundTruth, StoresACapturesRecordAndMaskInTheScanFolder) {
  const auto dir = temp_dir("store");
  profile::MachineProfile profile;
  sim::CameraSettings settings;
  settings.width = 320;
  settings.height = 240;
  settings.exposure.latency_s = 0;
  settings.exposure.exposure_s = 0.001;
  const sim::SteadyPlatter platter(30, 0);
  sim::VirtualCamera camera(simcam_test::scene_with(sim::ObjectKind::kVase),
                            sim::make_camera(profile, settings), settings, platter);
  const sim::CaptureResult shot = camera.capture();
  std::map<std::string, std::string> metadata;
  for (const auto& [k, v] : shot.metadata.items())
    metadata[k] = v.is_string() ? v.get<std::string>() : v.dump();
  sim::store_ground_truth(dir / "groundtruth", "0001", metadata);

  const nlohmann::json j =
      scanfolder::read_capture_truth(dir / "groundtruth" / "cameras" / "0001.json");
  EXPECT_NEAR(j["platter_angle_deg"].get<double>(), 30, 1e-9);
  const cv::Mat mask =
      cv::imread((dir / "groundtruth" / "masks" / "0001.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(mask.type(), CV_8UC1);
  ASSERT_EQ(mask.size(), cv::Size(320, 240));
  const cv::Mat labels =
      sim::render(camera.scene(), camera.camera(), 30).labels == uint8_t(sim::Part::kObject);
  EXPECT_EQ(cv::countNonZero(mask != labels), 0);
  EXPECT_THROW(sim::store_ground_truth(dir / "groundtruth", "0002", {{"width", "320"}}),
               std::runtime_error);
  std::filesystem::remove_all(dir);
}

TEST(GroundTruth, ObjectMeshIsWrittenInThePlatterFrame) {
  const auto dir = temp_dir("mesh");
  sim::SceneOptions o;
  o.objects = {sim::PlacedObject{sim::ObjectKind::kBox, {20, -10}, 30}};
  const sim::Scene scene = sim::build_scene(o);
  sim::write_object_mesh(scene, dir / "object.ply");
  const sim::Mesh back = sim::read_ply_mesh(dir / "object.ply");
  const sim::Mesh mesh = scene.object_mesh();
  ASSERT_EQ(back.positions.size(), mesh.positions.size());
  ASSERT_EQ(back.triangles.size(), mesh.triangles.size());
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    EXPECT_LT((back.positions[i] - mesh.positions[i]).norm(), 1e-4);
  }
  EXPECT_NEAR(back.bounds().center().x(), 20, 1e-3) << "placed on the platter, not recentred";
  EXPECT_THROW(sim::read_ply_mesh(dir / "missing.ply"), std::runtime_error);
  std::filesystem::remove_all(dir);
}

}  // namespace
