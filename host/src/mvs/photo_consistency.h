// The PatchMatch's score of one plane hypothesis at one reference pixel: 1 - NCC of the pixel's
// sparse window (COLMAP's window_step) against each source view through the plane's homography,
// the best half of the sources averaged. This is the MVS's hot loop: the reference window's sums
// are computed once per pixel, the homography is stepped across the window affinely, and the
// samples go 4 at a time through OpenCV's universal intrinsics (SSE2, NEON).
#pragma once

#include <Eigen/Dense>

#include <vector>

#include "mvs/view.h"

namespace mvs {

struct Plane {
  float depth;             // along the pixel's ray, z in the reference camera
  Eigen::Vector3f normal;  // unit, reference camera frame, towards the camera
};

class PhotoConsistency {
 public:
  static constexpr float kNoMatch = 2;  // the worst 1 - NCC

  // Up to 16 sources are used, the first ones.
  PhotoConsistency(const View& ref, const std::vector<const View*>& sources, int window_radius,
                   int window_step, float min_texture);

  // The viewing ray of pixel (x, y), z = 1.
  Eigen::Vector3f ray(int x, int y) const {
    return {K_inv_(0, 0) * float(x) + K_inv_(0, 1) * float(y) + K_inv_(0, 2),
            K_inv_(1, 1) * float(y) + K_inv_(1, 2), 1};
  }

  // Grey sum and centred sum of squares of the reference window at (x, y), the window fully
  // inside the image; false when the window is too flat to match.
  bool window_stats(int x, int y, float* sum, float* spread) const;

  // Aggregated 1 - NCC of `plane` at (x, y) given that pixel's window_stats; kNoMatch when the
  // plane faces away or no source sees the whole window. Stops early, returning a lower bound,
  // once the cost cannot come out below `bound`.
  float cost(int x, int y, const Plane& plane, float sum, float spread,
             float bound = kNoMatch + 1) const;

 private:
  struct Source {
    const float* pixels;
    size_t stride;
    float max_x, max_y;  // bilinear reads stay inside the image
    Eigen::Matrix3f KR;  // K_s R_rs K_r^-1
    Eigen::Vector3f Kt;  // K_s t_rs
  };

  float source_cost(const Source& s, const Eigen::Matrix3f& H, int x, int y, float sum,
                    float spread) const;

  const View& ref_;
  Eigen::Matrix3f K_inv_;
  std::vector<Source> sources_;
  int radius_;
  float inv_samples_, min_spread_;
  // The window's samples, padded to a multiple of 4 (SIMD lanes) with weight-0 copies of the
  // centre: offsets in pixels, and in floats from the reference window's centre.
  std::vector<float> offset_x_, offset_y_, weight_;
  std::vector<int> ref_offset_;
  size_t samples_ = 0;  // before padding
};

}  // namespace mvs
