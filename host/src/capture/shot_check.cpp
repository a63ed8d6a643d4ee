#include "capture/shot_check.h"

#include <algorithm>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

namespace capture {

namespace {

// libjpeg decodes a truncated JPEG with a warning, the missing part grey: demand its end marker.
bool truncated_jpeg(const std::vector<uint8_t>& data) {
  if (data.size() < 4 || data[0] != 0xFF || data[1] != 0xD8) return false;
  size_t end = data.size();
  while (end > 2 && data[end - 1] == 0) --end;  // some cameras pad the file
  return !(data[end - 2] == 0xFF && data[end - 1] == 0xD9);
}

}  // namespace

ShotQuality measure_shot(const std::vector<uint8_t>& encoded) {
  ShotQuality quality;
  if (encoded.empty() || truncated_jpeg(encoded)) return quality;
  const cv::Mat grey = cv::imdecode(encoded, cv::IMREAD_GRAYSCALE);
  if (grey.empty()) return quality;
  quality.decoded = true;
  quality.width = grey.cols;
  quality.height = grey.rows;
  cv::Mat laplacian;
  cv::Laplacian(grey, laplacian, CV_64F);
  cv::Scalar mean, deviation;
  cv::meanStdDev(laplacian, mean, deviation);
  quality.sharpness = deviation[0] * deviation[0];
  quality.mean_level = cv::mean(grey)[0];
  const int dark = cv::countNonZero(grey <= 2);
  const int bright = cv::countNonZero(grey >= 253);
  quality.clipped_fraction = static_cast<double>(dark + bright) / static_cast<double>(grey.total());
  return quality;
}

std::optional<std::string> ShotChecker::problem(const ShotQuality& q) const {
  std::ostringstream why;
  if (!q.decoded) return std::string("the image does not decode");
  if (q.mean_level < policy_.min_level || q.mean_level > policy_.max_level) {
    why << "exposure out of range: mean level " << q.mean_level << " not in " << policy_.min_level
        << ".." << policy_.max_level;
    return why.str();
  }
  if (q.clipped_fraction > policy_.max_clipped) {
    why << "exposure clipped: " << 100 * q.clipped_fraction << "% of the pixels black or white";
    return why.str();
  }
  const double median = running_median();
  if (median > 0 && q.sharpness < policy_.min_sharpness_ratio * median) {
    why << "blurred: sharpness " << q.sharpness << " below " << policy_.min_sharpness_ratio
        << " x the running median " << median;
    return why.str();
  }
  return std::nullopt;
}

double ShotChecker::running_median() const {
  if (accepted_.empty()) return 0;
  std::vector<double> sorted = accepted_;
  const auto middle = sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2);
  std::nth_element(sorted.begin(), middle, sorted.end());
  return *middle;
}

}  // namespace capture
