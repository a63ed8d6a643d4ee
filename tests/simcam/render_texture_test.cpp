// Texture filtering (sim/render_texture.h): a texture finer than the pixels averages out instead
// of aliasing, and every mip level stays registered with level 0 (a smooth texture looks the same
// at any footprint), so filtered texture does not shift on the surface.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/render_texture.h"

namespace {

// Black and white squares of one texel.
cv::Mat checkerboard(int size) {
  cv::Mat t(size, size, CV_8UC3);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) t.at<cv::Vec3b>(y, x) = cv::Vec3b::all((x + y) % 2 ? 255 : 0);
  }
  return t;
}

// One period of a sine along u and one along v: smooth enough that filtering leaves it alone.
cv::Mat smooth_waves(int size) {
  cv::Mat t(size, size, CV_8UC3);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const double a = 2 * M_PI * (x + 0.5) / size, b = 2 * M_PI * (y + 0.5) / size;
      t.at<cv::Vec3b>(y, x) =
          cv::Vec3b::all(cv::saturate_cast<uchar>(128 + 60 * std::sin(a) + 60 * std::cos(b)));
    }
  }
  return t;
}

TEST(TextureMips, HalveDownToEightTexels) {
  const sim::TextureMips mips = sim::build_texture_mips(checkerboard(256));
  ASSERT_EQ(mips.size(), 6u);  // 256, 128, 64, 32, 16, 8
  for (size_t k = 1; k < mips.size(); ++k) EXPECT_EQ(mips[k].cols * 2, mips[k - 1].cols);
  EXPECT_EQ(mips.back().rows, 8);
}

TEST(TextureMips, FinerThanThePixelAveragesInsteadOfAliasing) {
  const sim::TextureMips mips = sim::build_texture_mips(checkerboard(256));
  double worst_filtered = 0, worst_point = 0;
  for (float u = 3.1f; u < 200; u += 7.3f) {
    const float v = 0.37f * u + 11;
    // A pixel 4 texels wide covers as much black as white.
    worst_filtered =
        std::max(worst_filtered, std::abs(sim::sample_footprint(mips, u, v, 4).x() - 127.5));
    worst_point = std::max(worst_point, std::abs(sim::sample_bilinear(mips[0], u, v).x() - 127.5));
  }
  EXPECT_LT(worst_filtered, 8);
  EXPECT_GT(worst_point, 60);  // what one point per pixel gives
  // At or below one texel per pixel a lookup is the bilinear one: texel centres exactly.
  EXPECT_EQ(sim::sample_footprint(mips, 10.5f, 20.5f, 1).x(), 0);
  EXPECT_EQ(sim::sample_footprint(mips, 11.5f, 20.5f, 0.5f).x(), 255);
}

TEST(TextureMips, EveryLevelLinesUpWithTheTexture) {
  const cv::Mat texture = smooth_waves(256);
  const sim::TextureMips mips = sim::build_texture_mips(texture);
  double worst = 0;
  // Up to level 3: coarser levels hold too few texels per period to follow the sines.
  for (float footprint : {1.5f, 2.f, 3.f, 4.f, 6.f, 8.f}) {
    for (float u = 0.7f; u < 256; u += 9.1f) {
      const float v = std::fmod(1.9f * u + 5, 256.0f);
      const Eigen::Vector3f exact = sim::sample_bilinear(texture, u, v);
      worst = std::max(
          worst,
          double((sim::sample_footprint(mips, u, v, footprint) - exact).cwiseAbs().maxCoeff()));
    }
  }
  // Measured 0.95; level 3 read as if pyrDown kept texel centres in place (3.5 texels off): 9.6.
  EXPECT_LT(worst, 2);
}

}  // namespace
