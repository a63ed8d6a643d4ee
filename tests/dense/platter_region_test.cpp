// The platter's region in the dense stage (mvs/platter_region.h): the working volume from sparse
// points, which pixels see only the platter and at what depth, and PatchMatch leaving them out.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mvs/platter_region.h"
#include "synthetic_scene.h"

namespace {

// A camera `distance` from the axis and `height` above a platter top at z = 0 (mm), looking at
// the axis `aim` above the top.
mvs::View turntable_camera(float distance, float height, float aim, int width, int height_px) {
  mvs::View view;
  const Eigen::Vector3f centre(distance, 0, height), target(0, 0, aim);
  const Eigen::Vector3f z = (target - centre).normalized();
  const Eigen::Vector3f x = z.cross(Eigen::Vector3f::UnitZ()).normalized();
  const Eigen::Vector3f y = z.cross(x);  // image down: away from the platter's up
  view.R.row(0) = x;
  view.R.row(1) = y;
  view.R.row(2) = z;
  view.t = -view.R * centre;
  const float f = 1.2f * float(width);
  view.K << f, 0, 0.5f * float(width), 0, f, 0.5f * float(height_px), 0, 0, 1;
  view.gray = cv::Mat::zeros(height_px, width, CV_32F);
  return view;
}

mvs::PlatterRegion platter_region_at_origin() {
  mvs::PlatterRegion region;
  region.platter_radius = 130;
  region.volume_radius = 40;
  region.volume_height = 60;
  return region;
}

// Where the ray through pixel (x, y) meets the top, and its depth there.
Eigen::Vector3f on_top(const mvs::View& view, int x, int y, float* depth) {
  const Eigen::Vector3f ray = view.R.transpose() * view.K.inverse() * Eigen::Vector3f(x, y, 1);
  *depth = -view.center().z() / ray.z();
  return view.center() + *depth * ray;
}

TEST(PlatterOnlyDepth, IsTheTopsDepthWhereTheRayMissesTheWorkingVolume) {
  const mvs::View view = turntable_camera(450, 120, 40, 320, 240);
  const mvs::PlatterRegion region = platter_region_at_origin();
  const cv::Mat depth = mvs::platter_only_depth(view, region);
  ASSERT_EQ(depth.size(), view.gray.size());
  size_t platter = 0, checked = 0;
  for (int y = 0; y < depth.rows; ++y) {
    for (int x = 0; x < depth.cols; ++x) {
      const float got = depth.at<float>(y, x);
      float s = 0;
      const Eigen::Vector3f hit = on_top(view, x, y, &s);
      if (got > 0) {
        ++platter;
        EXPECT_NEAR(got, s, 1e-3f * s) << x << "," << y;
        EXPECT_LT(hit.head<2>().norm(), region.platter_radius + 1e-3f);
      }
      // The ray's closest approach to the axis, while it is below the volume's top: a sampled
      // check of the analytic test.
      if (!(s > 0) || hit.head<2>().norm() > region.platter_radius) {
        EXPECT_EQ(got, 0) << "off the platter or above its horizon: " << x << "," << y;
        continue;
      }
      bool crosses = false;
      for (int k = 0; k <= 400; ++k) {
        const Eigen::Vector3f p = view.center() + (hit - view.center()) * (k / 400.0f);
        crosses |= p.z() <= region.volume_height && p.head<2>().norm() <= region.volume_radius;
      }
      if (crosses) {
        EXPECT_EQ(got, 0) << "through the working volume: " << x << "," << y;
      }
      ++checked;
    }
  }
  EXPECT_GT(platter, 3000u) << "the platter in front of and beside the volume";
  EXPECT_GT(checked, platter);
}

TEST(PlatterRegion, FindsTheTopAndTheObjectsVolumeAmongSparsePoints) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> unit(0, 1);
  std::normal_distribution<float> noise(0, 0.2f);
  std::vector<Eigen::Vector3f> points;
  const auto on_disc = [&](float radius) {
    const float r = radius * std::sqrt(unit(rng)), a = 2 * float(M_PI) * unit(rng);
    return Eigen::Vector2f(r * std::cos(a), r * std::sin(a));
  };
  for (int i = 0; i < 3000; ++i) {  // the printed top, 1.5 mm above where the profile puts it
    const Eigen::Vector2f p = on_disc(125);
    points.emplace_back(p.x(), p.y(), 1.5f + noise(rng));
  }
  for (int i = 0; i < 800; ++i) {  // the object: 20 mm across its axis, 40 mm high
    const Eigen::Vector2f p = on_disc(20);
    points.emplace_back(p.x(), p.y(), 1.5f + 40 * unit(rng));
  }
  for (int i = 0; i < 40; ++i) {  // strays over the platter, well above it
    const Eigen::Vector2f p = on_disc(125);
    points.emplace_back(p.x(), p.y(), 8 + 20 * unit(rng));
  }
  cloud::PlatterGeometry geometry;
  geometry.radius = 130;
  std::string why;
  const auto region = mvs::platter_region(points, geometry, {}, {}, &why);
  ASSERT_TRUE(region) << why;
  EXPECT_NEAR(region->centre.z(), 1.5f, 0.3f);
  EXPECT_GT(region->up.z(), 0.999f);
  EXPECT_EQ(region->platter_radius, 130);
  // 20 x 1.15 + 15 and 40 x 1.15 + 15, less what the 99.5th percentile leaves out.
  EXPECT_NEAR(region->volume_radius, 38, 1.5f);
  EXPECT_NEAR(region->volume_height, 61, 2);

  points.resize(3000);  // nothing stands on it
  EXPECT_FALSE(mvs::platter_region(points, geometry, {}, {}, &why));
  EXPECT_NE(why.find("too few"), std::string::npos) << why;
  geometry.centre.z() = 40;  // a profile that is not this machine's: no top near it
  EXPECT_FALSE(mvs::platter_region(points, geometry, {}, {}, &why));
  EXPECT_NE(why.find("no platter top"), std::string::npos) << why;
}

// The sphere's scene with a platter under it: PatchMatch leaves the pixels that see only the
// platter without depth and counts them, and the sphere is measured as well as without one.
TEST(PatchMatch, LeavesThePlatterOnlyPixelsUnmatched) {
  const dense_test::Sphere sphere;
  std::vector<mvs::View> views;
  for (float angle : {0.0f, -10.0f, 10.0f})
    views.push_back(dense_test::ring_view(angle, 1.5f, 160, 120, sphere));
  // The ring's cameras stand at y = -0.15, looking at the sphere: "up" is -y, the top touches
  // the sphere's bottom.
  mvs::PlatterRegion region;
  region.centre = Eigen::Vector3f(0, sphere.radius, 0);
  region.up = -Eigen::Vector3f::UnitY();
  region.platter_radius = 1;
  region.volume_radius = 0.35f;
  region.volume_height = 0.7f;
  const cv::Mat platter = mvs::platter_only_depth(views[0], region);
  ASSERT_GT(cv::countNonZero(platter), 500);
  const mvs::DepthNormalMap plain =
      mvs::patch_match(views[0], {&views[1], &views[2]}, {1.0f, 2.0f}, {});
  const mvs::DepthNormalMap with_platter =
      mvs::patch_match(views[0], {&views[1], &views[2]}, {1.0f, 2.0f}, {}, &region);
  EXPECT_EQ(plain.platter_pixels, 0u);
  const int border = mvs::PatchMatchOptions().window_radius;
  const cv::Rect inner(border, border, platter.cols - 2 * border, platter.rows - 2 * border);
  EXPECT_EQ(with_platter.platter_pixels, size_t(cv::countNonZero(platter(inner))));
  cv::Mat platter_depths;
  with_platter.depth.copyTo(platter_depths, platter > 0);
  EXPECT_EQ(cv::countNonZero(platter_depths), 0);
  const mvs::DepthNormalMap truth = dense_test::true_maps(views[0], sphere);
  int plain_good = 0, platter_good = 0;
  for (int y = 0; y < truth.depth.rows; ++y) {
    for (int x = 0; x < truth.depth.cols; ++x) {
      const float d = truth.depth.at<float>(y, x);
      if (d <= 0) continue;
      plain_good += std::abs(plain.depth.at<float>(y, x) - d) < 0.005f * d;
      platter_good += std::abs(with_platter.depth.at<float>(y, x) - d) < 0.005f * d;
    }
  }
  EXPECT_GT(plain_good, 3000);
  EXPECT_GE(platter_good, plain_good * 99 / 100);
}

}  // namespace
