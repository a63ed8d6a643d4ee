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

TEST(PatchMatch, RecoversTheDepthOfATexturedSphere) {
  const Sphere sphere;
  std::vector<mvs::View> views;
  for (float angle : {0.0f, -10.0f, 10.0f}) views.push_back(dense_test::ring_view(angle, 1.5f, 160, 120, sphere));
  const mvs::DepthNormalMap truth = dense_test::true_maps(views[0], sphere);
  mvs::PatchMatchOptions options;
  const mvs::DepthNormalMap result =
      mvs::patch_match(views[0], {&views[1], &views[2]}, {1.0f, 2.0f}, options);
  int on_sphere = 0, measured = 0, accurate = 0, normal_ok = 0;
  for (int y = 0; y < 120; ++y) {
    for (int x = 0; x < 160; ++x) {
      const float d = truth.depth.at<float>(y, x);
      // Inside the silhouette by a window's width, where every window sees only the sphere.
      cv::Mat window = truth.depth(cv::Rect(std::max(x - 5, 0), std::max(y - 5, 0), 11, 11) &
                                   cv::Rect(0, 0, 160, 120));
      double low = 0;
      cv::minMaxLoc(window, &low);
      if (d <= 0 || low <= 0) continue;
      ++on_sphere;
      const float got = result.depth.at<float>(y, x);
      if (got <= 0) continue;
      ++measured;
      accurate += std::abs(got - d) < 0.005f * d;
      const cv::Vec3f n = result.normal.at<cv::Vec3f>(y, x), t = truth.normal.at<cv::Vec3f>(y, x);
      normal_ok += n.dot(t) > std::cos(15.0 * M_PI / 180);
    }
  }
  ASSERT_GT(on_sphere, 3000);
  EXPECT_GT(measured, 0.9 * on_sphere);
  EXPECT_GT(accurate, 0.9 * measured);
  EXPECT_GT(normal_ok, 0.7 * measured);
  // Background (black, no texture) gets no depth.
  EXPECT_EQ(result.depth.at<float>(2, 2), 0.0f);
}

TEST(GeometricFilter, DropsDepthsNoOtherViewConfirms) {
  const Sphere sphere;
  std::vector<mvs::View> views;
  for (float angle : {0.0f, 12.0f}) views.push_back(dense_test::ring_view(angle, 1.5f, 80, 60, sphere));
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
  for (int i = 0; i < 8; ++i) views.push_back(dense_test::ring_view(45.0f * i, 1.5f, 120, 90, sphere));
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
  for (int i = 0; i < 10; ++i) views.push_back(dense_test::ring_view(36.0f * i, 1.5f, 96, 72, sphere));
  const fs::path root = temp_dir("runmvs");
  ASSERT_TRUE(dense_test::write_workspace(views, sphere, false, root));
  std::vector<std::string> lines;
  mvs::MvsOptions options;
  options.patch_match.iterations = 3;
  const auto summary = mvs::run_mvs(root, options, [&](const std::string& l) { lines.push_back(l); });
  EXPECT_EQ(summary.views, 10u);
  EXPECT_EQ(lines.size(), 12u);  // a line per view, the geometric pass and the tie points
  ASSERT_TRUE(fs::exists(root / "stereo/depth_maps" / (views[0].name + ".geometric.bin")));
  // 3 pixels per point, not COLMAP's 5: these views are tiny and see each spot 2 or 3 times.
  const auto run = util::run_process({"colmap", "stereo_fusion", "--workspace_path", root.string(),
                                      "--input_type", "geometric", "--output_path",
                                      (root / "fused.ply").string(),
                                      "--StereoFusion.min_num_pixels", "3"});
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
