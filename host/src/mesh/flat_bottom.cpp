#include "mesh/flat_bottom.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace mesh {

cloud::PointCloud bottom_support(const cloud::PointCloud& cloud, double spacing,
                                 const FlatBottomOptions& options) {
  cloud::PointCloud support;
  if (cloud.empty() || !(spacing > 0)) return support;
  float lowest = cloud.points[0].z();
  for (const Eigen::Vector3f& p : cloud.points) lowest = std::min(lowest, p.z());
  const float band = lowest + float(options.band_spacings * spacing);
  Eigen::Vector2f low(INFINITY, INFINITY), high(-INFINITY, -INFINITY);
  for (const Eigen::Vector3f& p : cloud.points) {
    if (p.z() > band) continue;
    low = low.cwiseMin(p.head<2>());
    high = high.cwiseMax(p.head<2>());
  }
  const int pad = int(std::ceil(options.close_spacings)) + 1;
  const cv::Size size(int((high.x() - low.x()) / spacing) + 1 + 2 * pad,
                      int((high.y() - low.y()) / spacing) + 1 + 2 * pad);
  cv::Mat foot = cv::Mat::zeros(size, CV_8U);
  const auto cell = [&](const Eigen::Vector2f& p) {
    return cv::Point(int((p.x() - low.x()) / spacing) + pad,
                     int((p.y() - low.y()) / spacing) + pad);
  };
  for (const Eigen::Vector3f& p : cloud.points) {
    if (p.z() <= band) foot.at<uint8_t>(cell(p.head<2>())) = 255;
  }
  const int kernel = 2 * int(std::ceil(options.close_spacings / 2)) + 1;
  cv::morphologyEx(foot, foot, cv::MORPH_CLOSE,
                   cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(kernel, kernel)));
  // The inside of the outline: what the border's flood does not reach.
  cv::Mat outside = foot.clone();
  cv::floodFill(outside, cv::Point(0, 0), 255);
  foot |= ~outside;
  for (int y = 0; y < foot.rows; ++y) {
    for (int x = 0; x < foot.cols; ++x) {
      if (!foot.at<uint8_t>(y, x)) continue;
      support.points.emplace_back(low.x() + float((x - pad + 0.5) * spacing),
                                  low.y() + float((y - pad + 0.5) * spacing), 0.0f);
      support.normals.emplace_back(0.0f, 0.0f, -1.0f);
    }
  }
  return support;
}

void flatten_below_top(cloud::TriangleMesh& mesh) {
  for (Eigen::Vector3f& v : mesh.vertices) v.z() = std::max(v.z(), 0.0f);
}

}  // namespace mesh
