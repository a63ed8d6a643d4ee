#include "sim/render_exposure.h"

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

  cv::Mat sum(camera.height, camera.width, CV_32FC3, cv::Scalar::all(0));
  cv::Mat object_count(camera.height, camera.width, CV_8UC1, cv::Scalar(0));
  for (int k = 0; k < e.samples; ++k) {
    // Stratified: each sub-frame at the middle of its slice of the exposure.
    const double t = e.start_s + (e.end_s - e.start_s) * (k + 0.5) / e.samples;
    const double angle = e.samples == 1 ? e.angle_mid_deg : clock.true_angle_deg(t);
    const RenderImage r = render(scene, camera, angle);
    sum += r.colour;
    cv::add(object_count, (r.labels == static_cast<uint8_t>(Part::kObject)) / 255, object_count);
  }
  sum /= e.samples;
  if (settings.noise_sigma > 0) {
    cv::Mat noise(sum.size(), CV_32FC3);
    cv::RNG rng(noise_seed);
    rng.fill(noise, cv::RNG::NORMAL, cv::Scalar::all(0), cv::Scalar::all(settings.noise_sigma));
    sum += noise;
  }
  sum.convertTo(frame.image, CV_8UC3);  // rounds and saturates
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
