// A 360° turn of the result for sharing where HTML is not welcome: the mesh (or, without one,
// the cloud) drawn on the CPU from `frames` angles round the platter's axis, shaded by a light at
// the viewer, encoded as an animated WebP (libwebpmux's WebPAnimEncoder).
#pragma once

#include <opencv2/core.hpp>

#include <string>
#include <vector>

#include "cloud/point_cloud.h"

namespace report {

struct SpinOptions {
  int frames = 36;
  int width = 480, height = 360;
  int frame_ms = 100;
  float quality = 70;  // WebP's lossy quality, 0..100
  double elevation_deg = 20;
};

// The frames as drawn (BGR), for the tests.
std::vector<cv::Mat> spin_frames(const cloud::TriangleMesh& mesh, const SpinOptions& options);
std::vector<cv::Mat> spin_frames(const cloud::PointCloud& cloud, const SpinOptions& options);

// The animated WebP's bytes. Throws std::runtime_error when the encoder fails.
std::string encode_webp_animation(const std::vector<cv::Mat>& frames, const SpinOptions& options);

}  // namespace report
