// The renderer is geometrically right: points fixed to the platter appear where the ground-truth
// camera projects them, at every platter angle.
#include <gtest/gtest.h>

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/render.h"
#include "sim/scene.h"
#include "sim/scene_objects.h"
#include "simcam_scene.h"

namespace {

// A 2.4 mm square of pure red at p (platter frame), facing the camera at platter angle a.
sim::Mesh marker(const sim::PinholeCamera& cam, double angle_deg, const Eigen::Vector3f& p) {
  const Eigen::Vector3f centre =
      (sim::world_from_platter(angle_deg).inverse() * cam.world_from_camera.translation())
          .cast<float>();
  const Eigen::Vector3f n = (centre - p).normalized();
  const Eigen::Vector3f u = n.cross(Eigen::Vector3f::UnitZ()).normalized() * 2.4f;
  const Eigen::Vector3f v = n.cross(u).normalized() * 2.4f;
  sim::Mesh m = sim::make_rectangle(p - u / 2 - v / 2, u, v, 1, 1);
  m.part = sim::Part::kObject;
  return m;
}

// Centroid of the pixels near `around` where two renders differ, or (-1, -1) when none do.
cv::Point2d changed_centroid(const cv::Mat& a, const cv::Mat& b, const Eigen::Vector2d& around) {
  const cv::Rect window =
      cv::Rect(int(around.x()) - 10, int(around.y()) - 10, 21, 21) & cv::Rect(0, 0, a.cols, a.rows);
  cv::Mat diff;
  cv::absdiff(a(window), b(window), diff);
  cv::Mat grey;
  cv::cvtColor(diff, grey, cv::COLOR_BGR2GRAY);
  const cv::Mat changed = grey > 1;
  const cv::Moments m = cv::moments(changed, true);
  if (m.m00 < 1) return {-1, -1};
  return {window.x + m.m10 / m.m00, window.y + m.m01 / m.m00};
}

TEST(RenderGeometry, MarkersAppearWhereTheGroundTruthCameraProjectsThem) {
  // One render with markers and one without, per angle; each marker is found where it changed
  // the picture.
  const sim::PinholeCamera cam = simcam_test::test_camera();
  const std::vector<Eigen::Vector3f> points = {
      {0, 0, 80}, {90, 20, 10}, {-40, -70, 150}, {60, -60, 45}, {-100, 30, 200}};
  int checked = 0;
  const sim::Scene& base = simcam_test::scene_with(sim::ObjectKind::kBox);
  for (double angle : {0.0, 37.5, 121.0, 250.0, 333.3}) {
    sim::Scene scene = base;
    scene.textures.push_back(cv::Mat(8, 8, CV_8UC3, cv::Scalar(0, 0, 255)));
    for (const auto& p : points) {
      sim::Mesh m = marker(cam, angle, p);
      m.texture = static_cast<int>(scene.textures.size()) - 1;
      scene.turning.push_back(m);
    }
    const sim::RenderImage without = sim::render(base, cam, angle);
    const sim::RenderImage r = sim::render(scene, cam, angle);
    for (const auto& p : points) {
      Eigen::Vector2d expected;
      ASSERT_TRUE(sim::project_platter_point(cam, angle, p.cast<double>(), &expected));
      const double z = (sim::camera_from_platter(cam, angle) * p.cast<double>()).z();
      const cv::Point px(int(expected.x()), int(expected.y()));
      if (!cv::Rect(0, 0, cam.width, cam.height).contains(px)) continue;
      if (r.depth.at<float>(px) < z - 2) continue;  // behind the box
      const cv::Point2d found = changed_centroid(r.colour, without.colour, expected);
      EXPECT_NEAR(found.x, expected.x(), 1.0) << "angle " << angle << " point " << p.transpose();
      EXPECT_NEAR(found.y, expected.y(), 1.0) << "angle " << angle << " point " << p.transpose();
      EXPECT_NEAR(r.depth.at<float>(px), z, 1.5);
      ++checked;
    }
  }
  EXPECT_GE(checked, 18) << "too few markers visible to test";
}

TEST(RenderGeometry, EveryObjectPixelLiesOnTheObjectsSurface) {
  // Back-project object pixels with their depth: each must land on the box (80 × 60 × 70 mm).
  const sim::PinholeCamera cam = simcam_test::test_camera();
  const sim::Scene& scene = simcam_test::scene_with(sim::ObjectKind::kBox);
  const double angle = 28;
  const sim::RenderImage r = sim::render(scene, cam, angle);
  const Eigen::Isometry3d platter_from_camera = sim::camera_from_platter(cam, angle).inverse();
  int n = 0;
  double worst = 0;
  for (int y = 0; y < cam.height; y += 3) {
    for (int x = 0; x < cam.width; x += 3) {
      if (r.labels.at<uint8_t>(y, x) != uint8_t(sim::Part::kObject)) continue;
      const double z = r.depth.at<float>(y, x);
      const Eigen::Vector3d pc((x + 0.5 - cam.cx) / cam.fx * z, (y + 0.5 - cam.cy) / cam.fy * z, z);
      const Eigen::Vector3d p = platter_from_camera * pc;
      // Distance to the box surface: the smallest gap to a face, the point being inside or on it.
      const Eigen::Vector3d half(40, 30, 35);
      const Eigen::Vector3d q(std::abs(p.x()), std::abs(p.y()), std::abs(p.z() - 35));
      const double outside = (q - half).cwiseMax(0).norm();
      const double inside = std::min({half.x() - q.x(), half.y() - q.y(), half.z() - q.z()});
      worst = std::max(worst, outside > 0 ? outside : std::max(0.0, inside));
      ++n;
    }
  }
  EXPECT_GT(n, 1500);
  EXPECT_LT(worst, 0.5) << "mm off the box's surface";
}

TEST(RenderGeometry, RowSpansDrawExactlyWhatTheBoundingBoxWalkDraws) {
  // The fast walk (binned bands, row spans) against the plain one, pixel for pixel, on a scene
  // with large (backdrop), small (vase) and near-clipped (table) triangles.
  const sim::PinholeCamera cam = simcam_test::test_camera(480, 360);
  const sim::Scene& scene = simcam_test::scene_with(sim::ObjectKind::kVase);
  for (double angle : {0.0, 133.0}) {
    const sim::RenderImage fast = sim::render(scene, cam, angle, sim::Raster::kSpans);
    const sim::RenderImage plain = sim::render(scene, cam, angle, sim::Raster::kBoundingBox);
    EXPECT_EQ(cv::countNonZero(fast.labels != plain.labels), 0) << "at " << angle << "°";
    EXPECT_EQ(cv::norm(fast.depth, plain.depth, cv::NORM_INF), 0);
    EXPECT_EQ(cv::norm(fast.colour, plain.colour, cv::NORM_INF), 0);
  }
}

TEST(RenderScene, LabelsShowObjectPlatterAndBackgroundOnly) {
  const sim::PinholeCamera cam = simcam_test::test_camera();
  const sim::RenderImage r = sim::render(simcam_test::scene_with(sim::ObjectKind::kVase), cam, 0);
  const int total = cam.width * cam.height;
  const int object = cv::countNonZero(r.labels == uint8_t(sim::Part::kObject));
  const int platter = cv::countNonZero(r.labels == uint8_t(sim::Part::kPlatter));
  const int background = cv::countNonZero(r.labels == uint8_t(sim::Part::kBackground));
  EXPECT_EQ(object + platter + background, total) << "the backdrop must fill the view";
  EXPECT_GT(object, total / 20);
  EXPECT_GT(platter, total / 50);
  EXPECT_GT(background, total / 4);
}

TEST(RenderScene, BackgroundIsStaticAndTextured) {
  // The backdrop and table stay put while the platter turns, and carry features of their own
  // (what makes turntable photogrammetry hard: SfM must not lock onto them).
  const sim::PinholeCamera cam = simcam_test::test_camera();
  const sim::Scene& scene = simcam_test::scene_with(sim::ObjectKind::kVase);
  const sim::RenderImage a = sim::render(scene, cam, 0);
  const sim::RenderImage b = sim::render(scene, cam, 90);
  const uint8_t bg = uint8_t(sim::Part::kBackground);
  const cv::Mat both = (a.labels == bg) & (b.labels == bg);
  ASSERT_GT(cv::countNonZero(both), cam.width * cam.height / 4);
  cv::Mat diff;
  cv::absdiff(a.colour, b.colour, diff);
  std::vector<cv::Mat> channels;
  cv::split(diff, channels);
  for (const cv::Mat& c : channels) {
    double m = 0;
    cv::minMaxLoc(c, nullptr, &m, nullptr, nullptr, both);
    EXPECT_LT(m, 1e-3) << "a background pixel changed with the platter's angle";
  }
  cv::Mat grey, inner;
  a.colour.convertTo(grey, CV_8UC3);
  cv::cvtColor(grey, grey, cv::COLOR_BGR2GRAY);
  cv::erode(a.labels == bg, inner, cv::Mat(), cv::Point(-1, -1), 4);
  std::vector<cv::KeyPoint> keys;
  cv::SIFT::create()->detect(grey, keys, inner);
  EXPECT_GT(keys.size(), 100u) << "the background is textured";
}

// Mean colour of a render's pixels around a point (platter frame) at a platter angle.
cv::Scalar colour_at(const sim::RenderImage& r, const sim::PinholeCamera& cam, double angle,
                     const Eigen::Vector3d& p) {
  Eigen::Vector2d px;
  EXPECT_TRUE(sim::project_platter_point(cam, angle, p, &px));
  return cv::mean(r.colour(cv::Rect(int(px.x()) - 2, int(px.y()) - 2, 5, 5)));
}

TEST(RenderScene, LightingIsLambertianFromALightFixedInTheWorld) {
  // A white square's level is 255 × (ambient + diffuse × max(0, n·l)), n the normal of the side
  // seen, turned with the platter, l the world's light direction.
  const sim::PinholeCamera cam = simcam_test::test_camera(320, 240);
  struct Case {
    Eigen::Vector3f normal;  // platter frame
    double angle;
  };
  const std::vector<Case> cases = {{{0, -1, 0}, 0},
                                   {Eigen::Vector3f(-1, -1, 0).normalized(), 0},
                                   {Eigen::Vector3f(1, -1, 0).normalized(), 0},
                                   {Eigen::Vector3f(0, -1, 1).normalized(), 0},
                                   {{0, -1, 0}, 40},
                                   {{0, -1, 0}, -50}};
  std::vector<double> levels;
  for (const Case& c : cases) {
    sim::Scene scene;
    scene.textures = {cv::Mat(8, 8, CV_8UC3, cv::Scalar::all(255))};
    const Eigen::Vector3f centre(0, 0, 60);
    const Eigen::Vector3f u = c.normal.cross(Eigen::Vector3f::UnitZ()).normalized() * 40;
    const Eigen::Vector3f v = c.normal.cross(u).normalized() * 40;
    scene.turning.push_back(sim::make_rectangle(centre - u / 2 - v / 2, u, v, 1, 1));
    const sim::RenderImage r = sim::render(scene, cam, c.angle);
    const Eigen::Vector3f n = (sim::world_from_platter(c.angle).linear().cast<float>() * c.normal);
    const double expected =
        255 *
        (scene.light.ambient + scene.light.diffuse * std::max(0.0f, n.dot(scene.light.to_light)));
    const cv::Scalar got = colour_at(r, cam, c.angle, centre.cast<double>());
    for (int ch = 0; ch < 3; ++ch) {
      EXPECT_NEAR(got[ch], expected, 1.0) << "normal " << c.normal.transpose() << " at " << c.angle;
    }
    levels.push_back(got[0]);
  }
  EXPECT_GT(*std::max_element(levels.begin(), levels.end()) -
                *std::min_element(levels.begin(), levels.end()),
            50)
      << "the light must make a difference";
}

TEST(RenderScene, BunnyIsScaledOntoThePlatter) {
  if (!std::filesystem::exists(simcam_test::bunny_path())) {
    GTEST_SKIP() << "missing " << simcam_test::bunny_path();
  }
  sim::SceneOptions o;
  o.bunny_ply = simcam_test::bunny_path();
  const sim::Scene scene = sim::build_scene(o);
  const Eigen::AlignedBox3f box = scene.object_mesh().bounds();
  EXPECT_NEAR(box.min().z(), 0, 1e-3);
  EXPECT_NEAR(box.max().z(), o.bunny_height_mm, 1e-3);
  EXPECT_LT(box.sizes().head<2>().maxCoeff(), 150) << "fits the platter's object limit";
  const sim::RenderImage r = sim::render(scene, simcam_test::test_camera(), 90);
  EXPECT_GT(cv::countNonZero(r.labels == uint8_t(sim::Part::kObject)), 640 * 480 / 20);
}

TEST(RenderScene, UnknownObjectNameIsRefusedWithTheChoices) {
  EXPECT_EQ(sim::parse_object_kind("vase"), sim::ObjectKind::kVase);
  EXPECT_EQ(sim::parse_object_kind("ball"), sim::ObjectKind::kBall);
  try {
    sim::parse_object_kind("teapot");
    FAIL() << "accepted 'teapot'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("bunny, vase, box, ball or plain"), std::string::npos);
  }
}

}  // namespace
