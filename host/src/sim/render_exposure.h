// One exposure of the virtual camera: trigger-to-exposure latency, an exposure interval over
// which the platter may move (motion blur by averaging sub-frames), sensor noise, JPEG coding.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

#include "sim/render.h"
#include "sim/scene.h"
#include "sim/scene_motion.h"

namespace sim {

struct ExposureSettings {
  double latency_s = 0.05;       // trigger to the opening of the shutter
  double exposure_s = 1.0 / 60;  // shutter open
  double noise_sigma = 2.0;      // sensor noise, standard deviation in 8-bit levels
  int max_blur_samples = 48;     // most sub-frames averaged for one exposure
  double blur_step_px = 0.5;     // sub-frames so dense that no point moves further between two
};

// When the exposure of a trigger at trigger_s happened (simulated seconds) and where the
// platter truly was.
struct Exposure {
  double trigger_s = 0, start_s = 0, end_s = 0;
  double angle_start_deg = 0, angle_mid_deg = 0, angle_end_deg = 0;
  int samples = 1;  // sub-frames averaged
};

struct Frame {
  cv::Mat image;        // CV_8UC3 BGR
  cv::Mat object_mask;  // CV_8UC1: 255 where an object is seen in at least half the sub-frames
  Exposure exposure;
};

// Simulated time at which the exposure of a trigger at trigger_s ends.
double exposure_end_s(double trigger_s, const ExposureSettings& settings);

// Renders what a trigger at trigger_s captures; the clock must have reached exposure_end_s.
// The same seed gives the same noise.
Frame expose(const Scene& scene, const PinholeCamera& camera, const PlatterClock& clock,
             double trigger_s, const ExposureSettings& settings, uint64_t noise_seed);

// JPEG bytes of a BGR image at a quality of 1..100 (OpenCV's imencode); throws
// std::runtime_error when encoding fails.
std::vector<uint8_t> encode_jpeg(const cv::Mat& bgr, int quality);

}  // namespace sim
