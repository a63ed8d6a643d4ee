#include "report/contact_sheet.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <vector>

namespace report {

ShotTile make_tile(const std::filesystem::path& image,
                   const std::optional<std::filesystem::path>& mask, int long_side) {
  ShotTile tile;
  const cv::Mat full = cv::imread(image.string(), cv::IMREAD_COLOR);
  if (full.empty()) {
    tile.problem = "cannot be decoded as an image";
    return tile;
  }
  const double scale = std::min(1.0, double(long_side) / std::max(full.cols, full.rows));
  cv::Mat small;
  cv::resize(full, small, cv::Size(), scale, scale, cv::INTER_AREA);
  if (mask) {
    const cv::Mat m = cv::imread(mask->string(), cv::IMREAD_GRAYSCALE);
    if (!m.empty()) {
      tile.mask_fraction = double(cv::countNonZero(m > 127)) / double(m.total());
      cv::Mat fitted;
      cv::resize(m, fitted, small.size(), 0, 0, cv::INTER_NEAREST);
      std::vector<std::vector<cv::Point>> outline;
      cv::findContours(fitted > 127, outline, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
      cv::drawContours(small, outline, -1, cv::Scalar(60, 220, 60), 2, cv::LINE_AA);
    }
  }
  std::vector<uchar> bytes;
  cv::imencode(".jpg", small, bytes, {cv::IMWRITE_JPEG_QUALITY, 80});
  tile.jpeg.assign(bytes.begin(), bytes.end());
  return tile;
}

}  // namespace report
