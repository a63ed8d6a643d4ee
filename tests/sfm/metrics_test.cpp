// metrics.json and the table from a synthetic reconstruction whose figures are known: cameras on
// a ring, points projected exactly, one image not registered, one observation 2 px off; and one
// whose poses were put on the mapper's ring.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "evaluation/sparse_metrics.h"
#include "pipeline/metrics_json.h"
#include "test_support.h"

namespace {

constexpr int kShots = 8;

struct Synthetic {
  scanfolder::ScanInput input;
  sfm::ReconstructResult result;
  std::vector<sfm::ReferenceView> reference;
};

Synthetic synthetic() {
  Synthetic s;
  colmap::Camera camera;
  camera.id = 1;
  camera.model = colmap::CameraModel::kPinhole;
  camera.width = 640;
  camera.height = 480;
  camera.params = {500, 500, 320, 240};
  s.result.model.cameras[1] = camera;
  for (int i = 0; i < kShots; ++i) {
    scanfolder::Shot shot;
    shot.index = i;
    shot.name = "images/" + std::to_string(i) + ".jpg";
    shot.commanded_deg = 45.0 * i;
    s.input.shots.push_back(shot);
    if (i == 5) continue;  // not registered
    const double a = 45.0 * i * M_PI / 180;
    const Eigen::Vector3d c(4 * std::cos(a), 4 * std::sin(a), 1);
    const Eigen::Vector3d z = (-c).normalized(), x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
    Eigen::Matrix3d r;
    r.row(0) = x;
    r.row(1) = z.cross(x);
    r.row(2) = z;
    colmap::Image image;
    image.id = static_cast<uint32_t>(i + 1);
    image.camera_id = 1;
    image.name = shot.name;
    image.rotation = Eigen::Quaterniond(r);
    image.translation = -r * c;
    s.result.model.images[image.id] = image;
    // The reference is the same ring at twice the size, shifted: a similarity away.
    s.reference.push_back({std::to_string(i) + ".jpg", Eigen::Matrix3d::Identity(),
                           geometry::Pose::from_center(r, 2 * c + Eigen::Vector3d(1, 2, 3))});
  }
  const std::vector<Eigen::Vector3d> points = {{0, 0, 0}, {0.2, 0.1, 0.3}, {-0.1, 0.2, -0.2}};
  for (size_t p = 0; p < points.size(); ++p) {
    colmap::Point3D point;
    point.id = p + 1;
    point.xyz = points[p];
    for (auto& [id, image] : s.result.model.images) {
      Eigen::Vector2d xy = camera.project(image.rotation * point.xyz + image.translation);
      if (id == 1 && p == 0) xy.x() += 2.0;  // one observation 2 px off
      point.track.push_back({id, static_cast<uint32_t>(image.observations.size())});
      image.observations.push_back({xy, point.id});
    }
    s.result.model.points[point.id] = point;
  }
  s.result.mode = "incremental";
  s.result.pairs = 16;
  s.result.stages = {{"features", 1.5, "logs/features.log"},
                     {"matching", 2.5, "logs/matching.log"}};
  return s;
}

TEST(Metrics, FiguresOfAKnownReconstruction) {
  const Synthetic s = synthetic();
  const evaluation::Metrics m = evaluation::compute_metrics(s.input, s.result, &s.reference);
  EXPECT_EQ(m.images, kShots);
  EXPECT_EQ(m.registered, kShots - 1);
  EXPECT_DOUBLE_EQ(m.registered_ratio, 7.0 / 8);
  EXPECT_EQ(m.points, 3u);
  EXPECT_EQ(m.observations, 21u);
  EXPECT_DOUBLE_EQ(m.mean_track_length, 7);
  EXPECT_DOUBLE_EQ(m.mean_observations_per_image, 3);
  EXPECT_NEAR(m.mean_reprojection_error_px, 2.0 / 21, 1e-9);
  EXPECT_DOUBLE_EQ(m.total_seconds, 4.0);
  ASSERT_TRUE(m.ring.has_value());
  EXPECT_NEAR(m.ring->radius, 4, 1e-9);
  EXPECT_LT(m.ring->rms_residual, 1e-9);
  EXPECT_NEAR(*m.ring->rms_angle_error_deg, 0, 1e-6);
  ASSERT_TRUE(m.reference.has_value());
  EXPECT_EQ(m.reference->compared, kShots - 1);
  EXPECT_NEAR(m.reference->ring_radius, 8, 1e-9);
  EXPECT_LT(m.reference->max_position_error, 1e-9);
  EXPECT_LT(m.reference->max_rotation_error_deg, 1e-6);
  EXPECT_FALSE(m.shots[5].registered);
  EXPECT_FALSE(m.shots[5].angle_error_deg.has_value());
  EXPECT_NEAR(*m.shots[3].measured_deg, 135, 1e-6);
}

TEST(Metrics, JsonFileCarriesEveryFigure) {
  const Synthetic s = synthetic();
  const evaluation::Metrics m = evaluation::compute_metrics(s.input, s.result, &s.reference);
  sfm_test::TempDir dir("sfm-metrics");
  pipeline::write_metrics_json({m, {}, {}, {}, {}}, dir.path() / "metrics.json");
  std::ifstream in(dir.path() / "metrics.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("mode"), "incremental");
  EXPECT_EQ(j.at("images"), kShots);
  EXPECT_EQ(j.at("registered_images"), kShots - 1);
  EXPECT_DOUBLE_EQ(j.at("registered_ratio").get<double>(), 7.0 / 8);
  EXPECT_EQ(j.at("points"), 3);
  EXPECT_DOUBLE_EQ(j.at("mean_track_length").get<double>(), 7);
  EXPECT_DOUBLE_EQ(j.at("mean_observations_per_image").get<double>(), 3);
  EXPECT_NEAR(j.at("mean_reprojection_error_px").get<double>(), 2.0 / 21, 1e-9);
  EXPECT_EQ(j.at("pairs_matched"), 16);
  ASSERT_EQ(j.at("stages").size(), 2u);
  EXPECT_EQ(j.at("stages")[1].at("name"), "matching");
  EXPECT_DOUBLE_EQ(j.at("stages")[1].at("seconds").get<double>(), 2.5);
  EXPECT_DOUBLE_EQ(j.at("total_seconds").get<double>(), 4);
  EXPECT_NEAR(j.at("ring").at("radius").get<double>(), 4, 1e-9);
  EXPECT_TRUE(j.at("ring").contains("rms_residual"));
  EXPECT_TRUE(j.at("ring").contains("rms_angle_error_deg"));
  EXPECT_EQ(j.at("reference").at("compared_images"), kShots - 1);
  ASSERT_EQ(j.at("shots").size(), static_cast<size_t>(kShots));
  EXPECT_EQ(j.at("shots")[5].at("registered"), false);
  EXPECT_TRUE(j.at("shots")[5].at("angle_error_deg").is_null());
  EXPECT_NEAR(j.at("shots")[2].at("commanded_deg").get<double>(), 90, 1e-12);
  EXPECT_TRUE(j.at("shots")[2].at("angle_error_deg").is_number());

  std::ostringstream table;
  evaluation::print_table(m, table);
  EXPECT_NE(table.str().find("registered images                 7/8"), std::string::npos)
      << table.str();
  EXPECT_NE(table.str().find("images/5.jpg"), std::string::npos);
}

// When the poses were put on the mapper's ring, the ring and the angle errors are the mapper's.
TEST(Metrics, RingPosedModelIsMeasuredOnTheMappersPoses) {
  Synthetic s = synthetic();
  colmap::Model mapper = s.result.model;
  mapper.images.erase(7);                       // shot 6: posed from its angle only
  colmap::Image& turned = mapper.images.at(4);  // shot 3, seen 2° further on than commanded
  const Eigen::Matrix3d turn =
      Eigen::AngleAxisd(2 * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d center = turn * turned.center();
  turned.rotation = Eigen::Quaterniond(turned.rotation.toRotationMatrix() * turn.transpose());
  turned.translation = -(turned.rotation * center);
  s.result.mapper_model = mapper;
  s.result.mode = "incremental+ring";

  const evaluation::Metrics m = evaluation::compute_metrics(s.input, s.result, &s.reference);
  EXPECT_EQ(m.registered, kShots - 1);
  ASSERT_TRUE(m.mapper_registered.has_value());
  EXPECT_EQ(*m.mapper_registered, kShots - 2);
  EXPECT_TRUE(m.shots[6].registered);
  EXPECT_FALSE(m.shots[6].angle_error_deg.has_value());
  ASSERT_TRUE(m.shots[3].angle_error_deg && m.shots[0].angle_error_deg);
  EXPECT_NEAR(*m.shots[3].angle_error_deg - *m.shots[0].angle_error_deg, 2, 1e-6);
  EXPECT_GT(*m.ring->max_abs_angle_error_deg, 1.5);
  // The final poses are the ring's: they still match the reference exactly.
  EXPECT_LT(m.reference->max_rotation_error_deg, 1e-6);

  std::ostringstream table;
  evaluation::print_table(m, table);
  EXPECT_NE(table.str().find("registered by the mapper          6/8"), std::string::npos)
      << table.str();
  EXPECT_EQ(evaluation::to_json(m).at("mapper_registered_images"), kShots - 2);
}

}  // namespace
