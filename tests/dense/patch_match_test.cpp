// PatchMatch on a synthetic three-view turntable scene with known depth; COLMAP's depth-map
// format round trip, and stereo_fusion reading it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "cloud/ply.h"
#include "mvs/consistency.h"
#include "mvs/depth_map_io.h"
#include "mvs/mvs.h"
#include "synthetic_scene.h"
#include "util/process.h"

namespace {

namespace fs = std::filesystem;
using dense_test::Sphere;

fs::path temp_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("dense_" + std::to_string(::getpid()) + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(ColmapArray, RoundTripOfDepthAndNormalMaps) {
  cv::Mat depth(7, 5, CV_32F), normal(7, 5, CV_32FC3);
  cv::randu(depth, 0.5, 3.0);
  cv::randu(normal, -1, 1);
  const fs::path dir = temp_dir("array");
  mvs::write_colmap_array(depth, dir / "d.bin");
  mvs::write_colmap_array(normal, dir / "n.bin");
  EXPECT_EQ(cv::norm(mvs::read_colmap_array(dir / "d.bin"), depth, cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(mvs::read_colmap_array(dir / "n.bin"), normal, cv::NORM_INF), 0);
  // COLMAP's layout: header, then channel-planar row-major floats.
  std::ifstream in(dir / "n.bin", std::ios::binary);
  std::string header(6, '\0');
  in.read(header.data(), 6);
  EXPECT_EQ(header, "5&7&3&");
  float first_of_second_plane = 0;
  in.seekg(6 + 35 * 4);
  in.read(reinterpret_cast<char*>(&first_of_second_plane), 4);
  EXPECT_EQ(first_of_second_plane, normal.at<cv::Vec3f>(0, 0)[1]);
  std::ofstream(dir / "bad.bin") << "5&7&1&abc";
  EXPECT_THROW(mvs::read_colmap_array(dir / "bad.bin"), std::runtime_error);
  EXPECT_THROW(mvs::read_colmap_array(dir / "missing.bin"), std::runtime_error);
  fs::remove_all(dir);
}

struct SphereScore {
  int on_sphere = 0, measured = 0, accurate = 0, normal_ok = 0;
};

// Scores `result` on the pixels inside the sphere's silhouette by a window's width, where every
// window sees only the sphere: depth within 0.5 %, normal within 15 degrees.
SphereScore score_sphere(const mvs::DepthNormalMap& result, const mvs::DepthNormalMap& truth) {
  SphereScore s;
  const cv::Rect image(0, 0, truth.depth.cols, truth.depth.rows);
  for (int y = 0; y < truth.depth.rows; ++y) {
    for (int x = 0; x < truth.depth.cols; ++x) {
      const float d = truth.depth.at<float>(y, x);
      cv::Mat window = truth.depth(cv::Rect(x - 5, y - 5, 11, 11) & image);
      double low = 0;
      cv::minMaxLoc(window, &low);
      if (d <= 0 || low <= 0) continue;
      ++s.on_sphere;
      const float got = result.depth.at<float>(y, x);
      if (got <= 0) continue;
      ++s.measured;
      s.accurate += std::abs(got - d) < 0.005f * d;
      const cv::Vec3f n = result.normal.at<cv::Vec3f>(y, x), t = truth.normal.at<cv::Vec3f>(y, x);
      s.normal_ok += n.dot(t) > std::cos(15.0 * M_PI / 180);
    }
  }
  return s;
}

TEST(PatchMatch, RecoversTheDepthOfATexturedSphere) {
  const Sphere sphere;
  std::vector<mvs::View> views;
  for (float angle : {0.0f, -10.0f, 10.0f})
    views.push_back(dense_test::ring_view(angle, 1.5f, 160, 120, sphere));
  const mvs::DepthNormalMap truth = dense_test::true_maps(views[0], sphere);
  const mvs::DepthNormalMap result =
      mvs::patch_match(views[0], {&views[1], &views[2]}, {1.0f, 2.0f}, {});
  const SphereScore s = score_sphere(result, truth);
  ASSERT_GT(s.on_sphere, 3000);
  EXPECT_GT(s.measured, 0.97 * s.on_sphere);
  EXPECT_GT(s.accurate, 0.95 * s.measured);
  EXPECT_GT(s.normal_ok, 0.9 * s.measured);
  // Background (black, no texture) gets no depth.
  EXPECT_EQ(result.depth.at<float>(2, 2), 0.0f);
}

// Two pyramid levels (120 px, then 240 px refined from it) are as accurate as one, and a mask
// keeps the depths inside it.
TEST(PatchMatch, CoarseToFineKeepsTheAccuracyAndTheMask) {
  const Sphere sphere;
  std::vector<mvs::View> views;
  for (float angle : {0.0f, -10.0f, 10.0f})
    views.push_back(dense_test::ring_view(angle, 1.5f, 240, 180, sphere));
  const mvs::DepthNormalMap truth = dense_test::true_maps(views[0], sphere);
  views[0].mask = cv::Mat(180, 240, CV_8U, cv::Scalar(255));
  views[0].mask(cv::Rect(0, 0, 120, 180)).setTo(0);  // the left half is not the object
  mvs::PatchMatchOptions options;
  options.coarsest_size = 120;
  const mvs::DepthNormalMap result =
      mvs::patch_match(views[0], {&views[1], &views[2]}, {1.0f, 2.0f}, options);
  EXPECT_EQ(cv::countNonZero(result.depth(cv::Rect(0, 0, 120, 180))), 0);
  const SphereScore s = score_sphere(result, truth);
  ASSERT_GT(s.on_sphere, 8000);
  // Only the right half of the sphere is inside the mask.
  EXPECT_GT(s.measured, 0.97 * s.on_sphere / 2);
  EXPECT_LT(s.measured, 0.55 * s.on_sphere);
  EXPECT_GT(s.accurate, 0.95 * s.measured);
  EXPECT_GT(s.normal_ok, 0.9 * s.measured);
}

// The half-size view keeps each pixel centre's ray: a world point lands at (p + 0.5) / 2 - 0.5.
TEST(HalfSize, KeepsPixelCentresOnTheirRays) {
  const Sphere sphere;
  mvs::View view = dense_test::ring_view(20.0f, 1.5f, 64, 48, sphere);
  view.mask = cv::Mat(48, 64, CV_8U, cv::Scalar(0));
  view.mask(cv::Rect(0, 0, 32, 48)).setTo(255);
  const mvs::View half = mvs::half_size(view);
  ASSERT_EQ(half.width(), 32);
  ASSERT_EQ(half.height(), 24);
  const Eigen::Vector3f world(0.1f, -0.05f, 0.2f);
  const Eigen::Vector3f full = view.project(world), small = half.project(world);
  EXPECT_NEAR(small.x(), (full.x() + 0.5f) / 2 - 0.5f, 1e-4f);
  EXPECT_NEAR(small.y(), (full.y() + 0.5f) / 2 - 0.5f, 1e-4f);
  EXPECT_NEAR(small.z(), full.z(), 1e-5f);
  EXPECT_EQ(cv::countNonZero(half.mask), 16 * 24);
  EXPECT_NEAR(cv::mean(half.gray)[0], cv::mean(view.gray)[0], 1e-3);
}

TEST(GeometricFilter, DropsDepthsNoOtherViewConfirms) {
  const Sphere sphere;
  std::vector<mvs::View> views;
  for (float angle : {0.0f, 12.0f})
    views.push_back(dense_test::ring_view(angle, 1.5f, 80, 60, sphere));
  std::vector<mvs::DepthNormalMap> maps = {dense_test::true_maps(views[0], sphere),
                                           dense_test::true_maps(views[1], sphere)};
  const int before = cv::countNonZero(maps[0].depth);
  maps[0].depth(cv::Rect(30, 20, 10, 10)) *= 1.1f;  // a wrong patch
  const auto filtered = mvs::geometric_filter(views, maps, {{1}, {0}}, {});
  const int after = cv::countNonZero(filtered[0].depth);
  EXPECT_LE(after, before - 100);
  EXPECT_GT(after, before * 6 / 10);  // the far side of the sphere is seen by one view only
  EXPECT_EQ(cv::countNonZero(filtered[0].depth(cv::Rect(31, 21, 8, 8))), 0);
}

// Writes true maps of 8 views as geometric maps, then checks that stereo_fusion fuses them into
// points on the sphere: COLMAP reads the format as written.
TEST(StereoFusion, FusesTrueDepthMapsToPointsOnTheSurface) {
  if (!util::find_program("colmap")) GTEST_SKIP() << "colmap is not installed";
  const Sphere sphere;
  std::vector<mvs::View> views;
  for (int i = 0; i < 8; ++i)
    views.push_back(dense_test::ring_view(45.0f * i, 1.5f, 120, 90, sphere));
  const fs::path root = temp_dir("fusion");
  ASSERT_TRUE(dense_test::write_workspace(views, sphere, true, root));
  for (const mvs::View& v : views) {
    const auto maps = dense_test::true_maps(v, sphere);
    mvs::write_colmap_array(maps.depth, root / "stereo/depth_maps" / (v.name + ".geometric.bin"));
    mvs::write_colmap_array(maps.normal, root / "stereo/normal_maps" / (v.name + ".geometric.bin"));
  }
  const auto run = util::run_process({"colmap", "stereo_fusion", "--workspace_path", root.string(),
                                      "--input_type", "geometric", "--output_path",
                                      (root / "fused.ply").string()});
  ASSERT_TRUE(run && run->exit_code == 0) << (run ? run->output : "");
  const cloud::PointCloud fused = cloud::read_ply_cloud(root / "fused.ply");
  ASSERT_GT(fused.size(), 1000u);
  size_t on_surface = 0;
  for (const auto& p : fused.points) on_surface += std::abs(p.norm() - sphere.radius) < 0.003f;
  EXPECT_GT(on_surface, fused.size() * 99 / 100);
  fs::remove_all(root);
}

// The whole CPU MVS on a workspace: maps in COLMAP's layout, fused by stereo_fusion to the sphere.
TEST(RunMvs, WritesMapsThatFuseOntoTheSphere) {
  if (!util::find_program("colmap")) GTEST_SKIP() << "colmap is not installed";
  const Sphere sphere;
  std::vector<mvs::View> views;
  for (int i = 0; i < 10; ++i)
    views.push_back(dense_test::ring_view(36.0f * i, 1.5f, 96, 72, sphere));
  const fs::path root = temp_dir("runmvs");
  ASSERT_TRUE(dense_test::write_workspace(views, sphere, false, root));
  std::vector<std::string> lines;
  mvs::MvsOptions options;
  options.patch_match.iterations = 3;
  const auto summary =
      mvs::run_mvs(root, options, [&](const std::string& l) { lines.push_back(l); });
  EXPECT_EQ(summary.views, 10u);
  EXPECT_EQ(lines.size(), 12u);  // a line per view, the geometric pass and the tie points
  ASSERT_TRUE(fs::exists(root / "stereo/depth_maps" / (views[0].name + ".geometric.bin")));
  // 3 pixels per point, not COLMAP's 5: these views are tiny and see each spot 2 or 3 times.
  const auto run = util::run_process(
      {"colmap", "stereo_fusion", "--workspace_path", root.string(), "--input_type", "geometric",
       "--output_path", (root / "fused.ply").string(), "--StereoFusion.min_num_pixels", "3"});
  ASSERT_TRUE(run && run->exit_code == 0) << (run ? run->output : "");
  const cloud::PointCloud fused = cloud::read_ply_cloud(root / "fused.ply");
  ASSERT_GT(fused.size(), 300u);
  size_t on_surface = 0;
  // Within 5 % of the radius, about a pixel of these 96x72 views.
  for (const auto& p : fused.points) on_surface += std::abs(p.norm() - sphere.radius) < 0.015f;
  EXPECT_GT(on_surface, fused.size() * 95 / 100);
  EXPECT_THROW(mvs::run_mvs(root / "missing", options, nullptr), std::runtime_error);
  fs::remove_all(root);
}

}  // namespace
