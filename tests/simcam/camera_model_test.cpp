// The virtual camera's model: resolution and intrinsics from the machine profile with overrides,
// and, to a tenth of a pixel, the ground truth it writes (intrinsics and pose of each capture)
// projects points to where the rendered JPEG shows them (pixel-centre convention, principal
// point, axis directions, focal length in pixels).
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <iostream>

#include "profile/machine_profile.h"
#include "sim/capture_truth.h"
#include "sim/render_camera.h"

namespace {

TEST(CameraModel, ResolutionAndIntrinsicsComeFromTheProfile) {
  profile::MachineProfile p;
  p.camera_image_width = 1600;
  p.camera_image_height = 1200;
  p.camera_focal_px = 2000;
  p.camera_cx_px = 790;
  p.camera_distance_mm = 500;
  p.camera_height_mm = 150;
  p.camera_aim_height_mm = 50;
  const sim::PinholeCamera c = sim::make_camera(p, sim::CameraSettings{});
  EXPECT_EQ(c.width, 1600);
  EXPECT_EQ(c.height, 1200);
  EXPECT_DOUBLE_EQ(c.fx, 2000);
  EXPECT_DOUBLE_EQ(c.fy, 2000);
  EXPECT_DOUBLE_EQ(c.cx, 790);
  EXPECT_DOUBLE_EQ(c.cy, 600) << "no cy_px: the centre";
  const Eigen::Vector3d centre = c.world_from_camera.translation();
  EXPECT_NEAR(centre.y(), -500, 1e-9);
  EXPECT_NEAR(centre.z(), 150, 1e-9);
  // The optical axis passes through the aim point on the rotation axis: it projects to (cx, cy).
  const Eigen::Vector3d aim = c.world_from_camera.inverse() * Eigen::Vector3d(0, 0, 50);
  EXPECT_LT((c.project(aim) - Eigen::Vector2d(c.cx, c.cy)).norm(), 1e-9);
}

TEST(CameraModel, OverridesScaleTheProfilesIntrinsics) {
  profile::MachineProfile p;  // 1280 x 960, f = 1400, centred
  sim::CameraSettings s;
  s.width = 640;  // height follows the aspect ratio
  sim::PinholeCamera c = sim::make_camera(p, s);
  EXPECT_EQ(c.height, 480);
  EXPECT_DOUBLE_EQ(c.fx, 700);
  EXPECT_DOUBLE_EQ(c.cx, 320);
  EXPECT_DOUBLE_EQ(c.cy, 240);
  s = {};
  s.height = 720;
  s.focal_px = 1000;
  c = sim::make_camera(p, s);
  EXPECT_EQ(c.width, 960);
  EXPECT_DOUBLE_EQ(c.fx, 1000 * 0.75) << "--focal replaces the profile's, at its image size";
}

// A white disc of radius_mm at p (platter frame), facing the camera's centre (platter frame).
sim::Mesh disc(const Eigen::Vector3f& p, const Eigen::Vector3f& camera_centre, float radius_mm) {
  const Eigen::Vector3f n = (camera_centre - p).normalized();
  const Eigen::Vector3f u = n.cross(Eigen::Vector3f::UnitZ()).normalized() * radius_mm;
  const Eigen::Vector3f v = n.cross(u).normalized() * radius_mm;
  sim::Mesh m;
  constexpr int kSegments = 96;
  m.positions.push_back(p);
  for (int k = 0; k < kSegments; ++k) {
    const float a = 2 * float(M_PI) * k / kSegments;
    m.positions.push_back(p + u * std::cos(a) + v * std::sin(a));
  }
  for (int k = 0; k < kSegments; ++k) {
    m.add_triangle(0, 1 + k, 1 + (k + 1) % kSegments, {1, 1}, {1, 1}, {1, 1});
  }
  m.compute_normals();
  m.part = sim::Part::kObject;
  return m;
}

// Area centroid of a polygon (shoelace).
Eigen::Vector2d polygon_centroid(const std::vector<Eigen::Vector2d>& q, double* area_out) {
  double area = 0;
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < q.size(); ++i) {
    const Eigen::Vector2d& a = q[i];
    const Eigen::Vector2d& b = q[(i + 1) % q.size()];
    const double cross = a.x() * b.y() - b.x() * a.y();
    area += cross;
    c += (a + b) * cross;
  }
  *area_out = area / 2;
  return c / (3 * area);
}

TEST(CameraModel, WrittenGroundTruthProjectsToTheRenderedPixelsWithinATenthOfAPixel) {
  // White discs (5 mm radius, ~15 px) on a black scene, captured through VirtualCamera::capture()
  // at the profile's full resolution; each disc's outline projected with the capture's written
  // intrinsics and camera_from_platter gives the centroid its pixels must have. The pixels'
  // centres are at (col + 0.5, row + 0.5): a w/2 vs (w - 1)/2 principal point or a flipped axis
  // would be 0.5 px or more off.
  const profile::MachineProfile profile = profile::load_profile(SCANNER_MACHINE_PROFILE);
  sim::CameraSettings settings;
  settings.exposure.latency_s = 0;
  settings.exposure.exposure_s = 1e-4;
  settings.exposure.noise_sigma = 0;
  settings.jpeg_quality = 98;
  const sim::PinholeCamera cam = sim::make_camera(profile, settings);
  const std::vector<Eigen::Vector3f> points = {
      {0, 0, 70}, {60, -50, 10}, {-70, 40, 140}, {30, 60, 200}, {-55, -65, 105}};  // apart
  int checked = 0;
  double worst_outline = 0, worst_centre = 0;
  Eigen::Vector2d bias = Eigen::Vector2d::Zero();
  for (double angle : {0.0, 71.5, 190.0, 302.25}) {
    sim::Scene scene;
    scene.textures = {cv::Mat(8, 8, CV_8UC3, cv::Scalar::all(255))};
    scene.light.ambient = 1;
    scene.light.diffuse = 0;
    const Eigen::Vector3f centre =
        (sim::world_from_platter(angle).inverse() * cam.world_from_camera.translation())
            .cast<float>();
    for (const auto& p : points) scene.turning.push_back(disc(p, centre, 5.0f));
    const sim::SteadyPlatter platter(angle, 0);
    sim::VirtualCamera camera(scene, cam, settings, platter);
    const sim::CaptureResult shot = camera.capture();
    const cv::Mat image = cv::imdecode(shot.jpeg, cv::IMREAD_GRAYSCALE);
    ASSERT_EQ(image.size(), cv::Size(1280, 960)) << "the profile's resolution";

    const nlohmann::json& gt = shot.metadata["groundtruth"];
    const nlohmann::json& k = gt["camera"];
    ASSERT_EQ(k["model"], "PINHOLE");
    const double fx = k["fx"], fy = k["fy"], cx = k["cx"], cy = k["cy"];
    const Eigen::Isometry3d camera_from_platter =
        sim::isometry_from_json(gt["camera_from_platter"]);
    const auto project = [&](const Eigen::Vector3f& x) {
      const Eigen::Vector3d q = camera_from_platter * x.cast<double>();
      return Eigen::Vector2d(fx * q.x() / q.z() + cx, fy * q.y() / q.z() + cy);
    };
    cv::Mat blobs, stats, centroids;
    cv::connectedComponentsWithStats(image > 128, blobs, stats, centroids, 8, CV_32S);
    for (size_t i = 0; i < points.size(); ++i) {
      std::vector<Eigen::Vector2d> outline;
      for (size_t v = 1; v < scene.turning[i].positions.size(); ++v) {
        outline.push_back(project(scene.turning[i].positions[v]));
      }
      double area = 0;
      const Eigen::Vector2d expected = polygon_centroid(outline, &area);
      const Eigen::Vector2d projected_centre = project(points[i]);
      // The disc's own pixels: the bright blob under its expected centre.
      const cv::Point at(int(expected.x()), int(expected.y()));
      ASSERT_TRUE(cv::Rect(0, 0, image.cols, image.rows).contains(at)) << "disc in view";
      const int label = blobs.at<int>(at);
      ASSERT_GT(label, 0) << "disc " << i << " at " << angle << "° not drawn";
      ASSERT_NEAR(stats.at<int>(label, cv::CC_STAT_AREA), std::abs(area), 0.05 * std::abs(area))
          << "disc " << i << " at " << angle << "° is not alone";
      // Pixel (col, row) covers [col, col + 1) x [row, row + 1): its centre is col + 0.5.
      const Eigen::Vector2d found(centroids.at<double>(label, 0) + 0.5,
                                  centroids.at<double>(label, 1) + 0.5);
      const Eigen::Vector2d off = found - expected;
      bias += off;
      worst_outline = std::max(worst_outline, off.norm());
      worst_centre = std::max(worst_centre, (found - projected_centre).norm());
      EXPECT_LT(off.norm(), 0.1) << "disc " << i << " at " << angle << "°: found "
                                 << found.transpose() << ", expected " << expected.transpose();
      // The centre point itself: the same, plus the perspective shift of a disc's centroid.
      EXPECT_LT((found - projected_centre).norm(), 0.15) << "the disc's centre point, projected";
      ++checked;
    }
  }
  EXPECT_EQ(checked, 20);
  // Each disc's centroid scatters by a few hundredths of a pixel (its edge pixels are all or
  // nothing); a convention error would move them all the same way.
  bias /= checked;
  EXPECT_LT(bias.norm(), 0.02) << "a systematic offset: " << bias.transpose();
  std::cout << "worst offset from the projected outline's centroid " << worst_outline
            << " px, from the projected centre point " << worst_centre << " px; mean offset "
            << bias.transpose() << " px\n";
}

}  // namespace
