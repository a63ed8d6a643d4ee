#include "sim/render_texture.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace sim {

TextureMips build_texture_mips(const cv::Mat& texture) {
  TextureMips mips{texture};
  constexpr int kPad = 4;  // enough for pyrDown's 5-tap kernel
  while (std::min(mips.back().cols, mips.back().rows) >= 16) {
    const cv::Mat& fine = mips.back();
    cv::Mat padded, coarse;
    cv::copyMakeBorder(fine, padded, kPad, kPad, kPad, kPad, cv::BORDER_WRAP);
    cv::pyrDown(padded, coarse);
    mips.push_back(coarse(cv::Rect(kPad / 2, kPad / 2, fine.cols / 2, fine.rows / 2)).clone());
  }
  return mips;
}

Eigen::Vector3f sample_bilinear(const cv::Mat& tex, float u, float v) {
  const float x = u - 0.5f, y = v - 0.5f;
  const float fx0 = std::floor(x), fy0 = std::floor(y);
  const float ax = x - fx0, ay = y - fy0;
  auto wrap = [](long i, int n) { return static_cast<int>(((i % n) + n) % n); };
  const int x0 = wrap(static_cast<long>(fx0), tex.cols), x1 = (x0 + 1) % tex.cols;
  const int y0 = wrap(static_cast<long>(fy0), tex.rows), y1 = (y0 + 1) % tex.rows;
  const cv::Vec3b* r0 = tex.ptr<cv::Vec3b>(y0);
  const cv::Vec3b* r1 = tex.ptr<cv::Vec3b>(y1);
  auto at = [](const cv::Vec3b& c) { return Eigen::Vector3f(c[0], c[1], c[2]); };
  return (at(r0[x0]) * (1 - ax) + at(r0[x1]) * ax) * (1 - ay) +
         (at(r1[x0]) * (1 - ax) + at(r1[x1]) * ax) * ay;
}

Eigen::Vector3f sample_footprint(const TextureMips& mips, float u, float v, float footprint) {
  const float lod = footprint > 1 ? std::min(std::log2(footprint), float(mips.size() - 1)) : 0.0f;
  const int level = static_cast<int>(lod);
  const float blend = lod - level;
  // pyrDown centres coarse texel i on fine texel 2i, so level k's coordinate is
  // u / 2^k + (1 - 2^-k) / 2 (texel centres at +0.5 on every level).
  auto at_level = [&](int k) {
    const float scale = std::ldexp(1.0f, -k), shift = 0.5f * (1 - scale);
    return sample_bilinear(mips[k], u * scale + shift, v * scale + shift);
  };
  const Eigen::Vector3f fine = at_level(level);
  if (blend <= 0 || level + 1 >= static_cast<int>(mips.size())) return fine;
  const Eigen::Vector3f coarse = at_level(level + 1);
  return fine * (1 - blend) + coarse * blend;
}

}  // namespace sim
