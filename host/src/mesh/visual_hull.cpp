#include "mesh/visual_hull.h"

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace mesh {

std::vector<bool> outside_visual_hull(const std::vector<Eigen::Vector3f>& points,
                                      const std::vector<HullView>& views,
                                      const HullOptions& options) {
  std::vector<int> outside_count(points.size(), 0);
  for (const HullView& view : views) {
    if (view.mask.empty()) continue;
    const int margin = static_cast<int>(std::lround(
        options.margin_fraction * std::hypot(double(view.mask.cols), double(view.mask.rows))));
    cv::Mat grown;
    if (margin > 0) {
      cv::dilate(view.mask, grown,
                 cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * margin + 1, 2 * margin + 1}));
    } else {
      grown = view.mask;
    }
    for (size_t i = 0; i < points.size(); ++i) {
      const Eigen::Vector3d h = view.projection * points[i].cast<double>().homogeneous();
      if (!(h.z() > 0)) continue;
      const double x = h.x() / h.z(), y = h.y() / h.z();
      const int col = static_cast<int>(std::floor(x)), row = static_cast<int>(std::floor(y));
      if (col < 0 || row < 0 || col >= grown.cols || row >= grown.rows) continue;
      if (grown.at<uint8_t>(row, col) == 0) ++outside_count[i];
    }
  }
  std::vector<bool> outside(points.size());
  for (size_t i = 0; i < points.size(); ++i) outside[i] = outside_count[i] >= options.min_views;
  return outside;
}

}  // namespace mesh
