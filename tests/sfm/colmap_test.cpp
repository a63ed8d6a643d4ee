// The COLMAP side: the binary model reader against COLMAP's own writer (model_converter), and the
// runner's errors when colmap is missing or a stage fails.
#include <gtest/gtest.h>

#include <fstream>

#include "colmap/model.h"
#include "colmap/runner.h"
#include "test_support.h"
#include "util/process.h"

namespace {

colmap::Model small_model() {
  colmap::Model model;
  colmap::Camera camera;
  camera.id = 3;
  camera.model = colmap::CameraModel::kSimpleRadial;
  camera.width = 640;
  camera.height = 480;
  camera.params = {800.5, 321.25, 239.75, -0.0625};
  model.cameras[camera.id] = camera;
  for (uint32_t id : {1u, 2u}) {
    colmap::Image image;
    image.id = id;
    image.camera_id = camera.id;
    image.name = "images/000" + std::to_string(id) + ".jpg";
    image.rotation =
        Eigen::Quaterniond(Eigen::AngleAxisd(0.25 * id, Eigen::Vector3d(0, 1, 0.2).normalized()));
    image.translation = Eigen::Vector3d(0.5 * id, -0.25, 4.0);
    image.observations = {{{100.5, 200.25}, 7}, {{300.0, 50.0}, colmap::Observation::kNoPoint}};
    model.images[id] = image;
  }
  colmap::Point3D point;
  point.id = 7;
  point.xyz = Eigen::Vector3d(0.125, -0.5, 0.75);
  point.rgb[0] = 10;
  point.rgb[1] = 200;
  point.rgb[2] = 255;
  point.error = 0.375;
  point.track = {{1, 0}, {2, 0}};
  model.points[point.id] = point;
  return model;
}

TEST(ColmapModel, BinaryReaderReadsWhatColmapWrites) {
  SFM_REQUIRE_COLMAP();
  sfm_test::TempDir dir("sfm-model");
  const colmap::Model written = small_model();
  colmap::write_text_model(written, dir.path() / "text");
  std::filesystem::create_directories(dir.path() / "bin");
  const auto converted = util::run_process({"colmap", "model_converter", "--input_path",
                                            (dir.path() / "text").string(), "--output_path",
                                            (dir.path() / "bin").string(), "--output_type", "BIN"});
  ASSERT_TRUE(converted && converted->exit_code == 0) << (converted ? converted->output : "");
  ASSERT_TRUE(colmap::has_binary_model(dir.path() / "bin"));

  const colmap::Model read = colmap::read_binary_model(dir.path() / "bin");
  ASSERT_EQ(read.cameras.size(), 1u);
  const colmap::Camera& camera = read.cameras.at(3);
  EXPECT_EQ(camera.model, colmap::CameraModel::kSimpleRadial);
  EXPECT_EQ(camera.width, 640u);
  EXPECT_EQ(camera.params, written.cameras.at(3).params);
  ASSERT_EQ(read.images.size(), 2u);
  for (const auto& [id, image] : written.images) {
    const colmap::Image& got = read.images.at(id);
    EXPECT_EQ(got.name, image.name);
    EXPECT_EQ(got.camera_id, 3u);
    EXPECT_LT(got.rotation.angularDistance(image.rotation), 1e-12);
    EXPECT_LT((got.translation - image.translation).norm(), 1e-12);
    ASSERT_EQ(got.observations.size(), 2u);
    EXPECT_EQ(got.observations[0].xy, image.observations[0].xy);
    EXPECT_EQ(got.observations[0].point3d_id, 7u);
    EXPECT_EQ(got.observations[1].point3d_id, colmap::Observation::kNoPoint);
  }
  ASSERT_EQ(read.points.size(), 1u);
  const colmap::Point3D& point = read.points.at(7);
  EXPECT_EQ(point.xyz, written.points.at(7).xyz);
  EXPECT_EQ(point.rgb[1], 200);
  EXPECT_EQ(point.error, 0.375);
  ASSERT_EQ(point.track.size(), 2u);
  EXPECT_EQ(point.track[1].image_id, 2u);
}

TEST(ColmapModel, TruncatedFileIsNamed) {
  SFM_REQUIRE_COLMAP();
  sfm_test::TempDir dir("sfm-model-truncated");
  colmap::write_text_model(small_model(), dir.path());
  ASSERT_EQ(util::run_process({"colmap", "model_converter", "--input_path", dir.path().string(),
                               "--output_path", dir.path().string(), "--output_type", "BIN"})
                ->exit_code,
            0);
  std::filesystem::resize_file(dir.path() / "images.bin", 40);
  try {
    colmap::read_binary_model(dir.path());
    FAIL() << "a truncated images.bin was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("images.bin"), std::string::npos) << e.what();
  }
}

TEST(ColmapModel, ProjectsThroughTheCamera) {
  const colmap::Camera camera = small_model().cameras.at(3);
  const Eigen::Vector2d centre = camera.project({0, 0, 2});
  EXPECT_EQ(centre, Eigen::Vector2d(321.25, 239.75));
  const Eigen::Vector2d off = camera.project({0.5, 0, 1});  // r^2 = 0.25: scale 1 - 0.015625
  EXPECT_NEAR(off.x(), 321.25 + 800.5 * 0.5 * (1 - 0.015625), 1e-9);
}

TEST(ColmapRunner, MissingColmapNamesThePackage) {
  sfm_test::TempDir dir("sfm-runner-missing");
  try {
    colmap::ColmapRunner runner(dir.path(), {}, "colmap-that-is-not-installed");
    FAIL() << "a missing program was accepted";
  } catch (const colmap::ColmapError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("not found"), std::string::npos) << message;
    EXPECT_NE(message.find("apt-get install colmap"), std::string::npos) << message;
  }
}

TEST(ColmapRunner, FailedStageNamesItselfAndQuotesTheLog) {
  SFM_REQUIRE_COLMAP();
  sfm_test::TempDir dir("sfm-runner-failure");
  std::vector<std::string> progress;
  colmap::ColmapRunner runner(dir.path() / "logs",
                              [&progress](const std::string& line) { progress.push_back(line); });
  try {
    runner.run("features", "feature_extractor",
               {"--database_path", (dir.path() / "db.db").string(), "--image_path",
                (dir.path() / "no-such-folder").string()});
    FAIL() << "a failing stage was not reported";
  } catch (const colmap::ColmapError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("'features'"), std::string::npos) << message;
    EXPECT_NE(message.find("feature_extractor"), std::string::npos) << message;
    EXPECT_NE(message.find("features.log"), std::string::npos) << message;
  }
  ASSERT_TRUE(std::filesystem::is_regular_file(dir.path() / "logs/features.log"));
  ASSERT_EQ(runner.timings().size(), 1u);
  EXPECT_EQ(runner.timings()[0].name, "features");
  ASSERT_FALSE(progress.empty());
  EXPECT_EQ(progress[0], "features: colmap feature_extractor");
}

TEST(ColmapRunner, LastLines) {
  EXPECT_EQ(colmap::last_lines("a\nb\nc\n", 2), "b\nc\n");
  EXPECT_EQ(colmap::last_lines("a\nb", 5), "a\nb");
  EXPECT_EQ(colmap::last_lines("", 3), "");
}

}  // namespace
