#include "mvs/photo_consistency.h"

#include <opencv2/core/hal/intrin.hpp>

#include <array>
#include <cmath>

namespace mvs {

PhotoConsistency::PhotoConsistency(const View& ref, const std::vector<const View*>& sources,
                                   int window_radius, int window_step, float min_texture)
    : ref_(ref), K_inv_(ref.K.inverse()), radius_(window_radius) {
  for (const View* s : sources) {
    if (sources_.size() == 16) break;
    const Eigen::Matrix3f R = s->R * ref.R.transpose();
    const Eigen::Vector3f t = s->t - R * ref.t;
    sources_.push_back({s->gray.ptr<float>(), s->gray.step1(), float(s->gray.cols - 1),
                        float(s->gray.rows - 1), s->K * R * K_inv_, s->K * t});
  }
  const int stride = int(ref.gray.step1());
  for (int dy = -window_radius; dy <= window_radius; dy += window_step) {
    for (int dx = -window_radius; dx <= window_radius; dx += window_step) {
      offset_x_.push_back(float(dx));
      offset_y_.push_back(float(dy));
      weight_.push_back(1);
      ref_offset_.push_back(dy * stride + dx);
    }
  }
  samples_ = weight_.size();
  while (weight_.size() % 4) {
    offset_x_.push_back(0);
    offset_y_.push_back(0);
    weight_.push_back(0);
    ref_offset_.push_back(0);
  }
  inv_samples_ = 1 / float(samples_);
  min_spread_ = min_texture * float(samples_);
}

bool PhotoConsistency::window_stats(int x, int y, float* sum, float* spread) const {
  const float* centre = ref_.gray.ptr<float>(y) + x;
  float s = 0, ss = 0;
  for (size_t k = 0; k < samples_; ++k) {
    const float a = centre[ref_offset_[k]];
    s += a;
    ss += a * a;
  }
  *sum = s;
  *spread = ss - s * s * inv_samples_;
  return *spread >= min_spread_;
}

float PhotoConsistency::cost(int x, int y, const Plane& plane, float sum, float spread,
                             float bound) const {
  const Eigen::Vector3f r = ray(x, y);
  const float dp = plane.depth * plane.normal.dot(r);
  if (!(dp < 0) || !(plane.depth > 0)) return kNoMatch;
  // Points X on the plane satisfy n.X / dp = 1, so X_s = (R + t n^T / dp) X: a homography.
  const Eigen::RowVector3f to_plane = plane.normal.transpose() * K_inv_ / dp;
  const size_t count = sources_.size();
  if (count == 0) return kNoMatch;
  // The best half is averaged: a source that sees an occlusion or a highlight does not spoil the
  // score. Costs are >= 0, so once all but m sources are scored, the best half is at least the
  // sum of the (best - m) lowest so far: a bound that rejects most bad planes a source early.
  const size_t best = (count + 1) / 2;
  std::array<float, 16> costs;  // the ones scored so far, ascending
  for (size_t k = 0; k < count; ++k) {
    const Eigen::Matrix3f H = sources_[k].KR + sources_[k].Kt * to_plane;
    const float c = source_cost(sources_[k], H, x, y, sum, spread);
    size_t at = k;
    for (; at > 0 && costs[at - 1] > c; --at) costs[at] = costs[at - 1];
    costs[at] = c;
    const size_t left = count - k - 1;
    if (left < best) {
      float low = 0;
      for (size_t i = 0; i < best - left; ++i) low += costs[i];
      low /= float(best);
      if (low >= bound) return low;
    }
  }
  float total = 0;
  for (size_t i = 0; i < best; ++i) total += costs[i];
  return total / float(best);
}

// No Eigen inside the window loop: unoptimised (Debug) Eigen would be 30x slower, and the loop
// is what the MVS spends its time in.
float PhotoConsistency::source_cost(const Source& s, const Eigen::Matrix3f& H, int x, int y,
                                    float sum, float spread) const {
  const float fx = float(x), fy = float(y);
  const float bz = H(2, 0) * fx + H(2, 1) * fy + H(2, 2);
  if (!(bz > 0)) return kNoMatch;
  const float inv_z = 1 / bz;
  const float u0 = (H(0, 0) * fx + H(0, 1) * fy + H(0, 2)) * inv_z;
  const float v0 = (H(1, 0) * fx + H(1, 1) * fy + H(1, 2)) * inv_z;
  // The homography's derivative at the centre steps across the window: across 2r pixels its
  // perspective term changes by about r / f times the views' rotation, a few thousandths of a
  // pixel here, and it saves a division per sample.
  const float ux = (H(0, 0) - u0 * H(2, 0)) * inv_z, uy = (H(0, 1) - u0 * H(2, 1)) * inv_z;
  const float vx = (H(1, 0) - v0 * H(2, 0)) * inv_z, vy = (H(1, 1) - v0 * H(2, 1)) * inv_z;
  const float r = float(radius_);
  const float reach_u = r * (std::abs(ux) + std::abs(uy));
  const float reach_v = r * (std::abs(vx) + std::abs(vy));
  if (!(u0 - reach_u >= 0 && v0 - reach_v >= 0 && u0 + reach_u < s.max_x &&
        v0 + reach_v < s.max_y)) {
    return kNoMatch;
  }
  const float* centre = ref_.gray.ptr<float>(y) + x;
  const float* pixels = s.pixels;
  const float* below = s.pixels + s.stride;
  const cv::v_float32x4 u_0 = cv::v_setall_f32(u0), v_0 = cv::v_setall_f32(v0);
  const cv::v_float32x4 u_x = cv::v_setall_f32(ux), u_y = cv::v_setall_f32(uy);
  const cv::v_float32x4 v_x = cv::v_setall_f32(vx), v_y = cv::v_setall_f32(vy);
  const cv::v_float32x4 stride = cv::v_setall_f32(float(s.stride));
  cv::v_float32x4 sb = cv::v_setzero_f32(), sbb = sb, sab = sb;
  for (size_t k = 0; k < weight_.size(); k += 4) {
    const cv::v_float32x4 ox = cv::v_load(&offset_x_[k]), oy = cv::v_load(&offset_y_[k]);
    const cv::v_float32x4 u = cv::v_fma(oy, u_y, cv::v_fma(ox, u_x, u_0));
    const cv::v_float32x4 v = cv::v_fma(oy, v_y, cv::v_fma(ox, v_x, v_0));
    // Non-negative, so truncation is floor; the index is exact in float below 2^24 pixels.
    const cv::v_float32x4 x0 = cv::v_cvt_f32(cv::v_trunc(u)), y0 = cv::v_cvt_f32(cv::v_trunc(v));
    const cv::v_int32x4 at = cv::v_round(cv::v_fma(y0, stride, x0));
    const cv::v_float32x4 wx = u - x0, wy = v - y0;
    const cv::v_float32x4 p00 = cv::v_lut(pixels, at), p01 = cv::v_lut(pixels + 1, at);
    const cv::v_float32x4 p10 = cv::v_lut(below, at), p11 = cv::v_lut(below + 1, at);
    const cv::v_float32x4 top = cv::v_fma(wx, p01 - p00, p00);
    const cv::v_float32x4 bottom = cv::v_fma(wx, p11 - p10, p10);
    const cv::v_float32x4 b = cv::v_fma(wy, bottom - top, top) * cv::v_load(&weight_[k]);
    const cv::v_float32x4 a = cv::v_lut(centre, cv::v_load(&ref_offset_[k]));
    sb += b;
    sbb = cv::v_fma(b, b, sbb);
    sab = cv::v_fma(a, b, sab);
  }
  const float sum_b = cv::v_reduce_sum(sb);
  const float spread_b = cv::v_reduce_sum(sbb) - sum_b * sum_b * inv_samples_;
  if (!(spread_b > min_spread_)) return kNoMatch;
  return 1 - (cv::v_reduce_sum(sab) - sum * sum_b * inv_samples_) / std::sqrt(spread * spread_b);
}

}  // namespace mvs
