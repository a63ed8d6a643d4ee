#include "sim/render_exposure.h"

#include <tbb/parallel_for.h>

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sim {
namespace {

// Sub-frames for an exposure: enough that the fastest scene point (at the rim of the turning
// geometry, nearest the camera) moves at most blur_step_px between two of them.
int blur_samples(const Scene& scene, const PinholeCamera& camera, const PlatterClock& clock,
                 const Exposure& e, const ExposureSettings& settings) {
  if (e.end_s <= e.start_s) return 1;
  double lo = e.angle_start_deg, hi = lo;
  for (int k = 1; k <= 16; ++k) {
    const double a = clock.true_angle_deg(e.start_s + (e.end_s - e.start_s) * k / 16);
    lo = std::min(lo, a);
    hi = std::max(hi, a);
  }
  const double radius = scene.turning_radius_mm;
  const double nearest =
      std::max(50.0, camera.world_from_camera.translation().head<2>().norm() - radius);
  const double travel_px =
      (hi - lo) * M_PI / 180 * radius * std::max(camera.fx, camera.fy) / nearest;
  const int n = static_cast<int>(std::ceil(travel_px / settings.blur_step_px));
  return std::clamp(n, 1, std::max(1, settings.max_blur_samples));
}

// Adds Gaussian sensor noise and quantises to 8 bits (rounding, saturating), in parallel bands
// of rows; each band's generator is seeded from the seed and the band, so a seed repeats the
// image exactly.
cv::Mat noisy_8bit(const cv::Mat& colour, double sigma, uint64_t seed) {
  constexpr int kRows = 32;
  cv::Mat out(colour.size(), CV_8UC3);
  const int bands = (colour.rows + kRows - 1) / kRows;
  tbb::parallel_for(0, bands, [&](int band) {
    const cv::Range rows(band * kRows, std::min(colour.rows, (band + 1) * kRows));
    cv::Mat dst = out.rowRange(rows);
    if (sigma <= 0) {
      colour.rowRange(rows).convertTo(dst, CV_8UC3);
      return;
    }
    cv::Mat noise(rows.size(), colour.cols, CV_32FC3);
    cv::RNG rng(seed * 0x9E3779B97F4A7C15ull + static_cast<uint64_t>(band) + 1);
    rng.fill(noise, cv::RNG::NORMAL, cv::Scalar::all(0), cv::Scalar::all(sigma));
    noise += colour.rowRange(rows);
    noise.convertTo(dst, CV_8UC3);
  });
  return out;
}

}  // namespace

double exposure_end_s(double trigger_s, const ExposureSettings& settings) {
  return trigger_s + settings.latency_s + settings.exposure_s;
}

Frame expose(const Scene& scene, const PinholeCamera& camera, const PlatterClock& clock,
             double trigger_s, const ExposureSettings& settings, uint64_t noise_seed) {
  Frame frame;
  Exposure& e = frame.exposure;
  e.trigger_s = trigger_s;
  e.start_s = trigger_s + settings.latency_s;
  e.end_s = e.start_s + settings.exposure_s;
  e.angle_start_deg = clock.true_angle_deg(e.start_s);
  e.angle_mid_deg = clock.true_angle_deg((e.start_s + e.end_s) / 2);
  e.angle_end_deg = clock.true_angle_deg(e.end_s);
  e.samples = blur_samples(scene, camera, clock, e, settings);

  cv::Mat sum, object_count;
  for (int k = 0; k < e.samples; ++k) {
    // Stratified: each sub-frame at the middle of its slice of the exposure.
    const double t = e.start_s + (e.end_s - e.start_s) * (k + 0.5) / e.samples;
    const double angle = e.samples == 1 ? e.angle_mid_deg : clock.true_angle_deg(t);
    const RenderImage r = render(scene, camera, angle);
    const cv::Mat object = (r.labels == static_cast<uint8_t>(Part::kObject)) / 255;
    if (k == 0) {  // the first sub-frame's buffers become the sums (a still shot copies nothing)
      sum = r.colour;
      object_count = object;
    } else {
      sum += r.colour;
      object_count += object;
    }
  }
  if (e.samples > 1) sum /= e.samples;
  frame.image = noisy_8bit(sum, settings.noise_sigma, noise_seed);
  frame.object_mask = object_count * 2 >= e.samples;
  return frame;
}

std::vector<uint8_t> encode_jpeg(const cv::Mat& bgr, int quality) {
  std::vector<uint8_t> jpeg;
  const std::vector<int> params = {cv::IMWRITE_JPEG_QUALITY, std::clamp(quality, 1, 100)};
  if (!cv::imencode(".jpg", bgr, jpeg, params)) {
    throw std::runtime_error("JPEG encoding failed");
  }
  return jpeg;
}

}  // namespace sim
