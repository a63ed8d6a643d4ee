#include "mesh/depth_buffer.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace mesh {

cv::Mat depth_buffer(const cloud::TriangleMesh& mesh, const Eigen::Matrix<double, 3, 4>& projection,
                     int width, int height, cv::Mat* faces) {
  cv::Mat depth(height, width, CV_32F, cv::Scalar(std::numeric_limits<float>::infinity()));
  if (faces) faces->create(height, width, CV_32S), faces->setTo(-1);
  std::vector<Eigen::Vector3d> pixels(mesh.vertices.size());  // x, y, depth
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d h = projection * mesh.vertices[i].cast<double>().homogeneous();
    pixels[i] = {h.x() / h.z(), h.y() / h.z(), h.z()};
  }
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Eigen::Vector3i& f = mesh.triangles[t];
    const Eigen::Vector3d& a = pixels[size_t(f[0])];
    const Eigen::Vector3d& b = pixels[size_t(f[1])];
    const Eigen::Vector3d& c = pixels[size_t(f[2])];
    if (!(a.z() > 0 && b.z() > 0 && c.z() > 0)) continue;
    const double area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
    if (std::abs(area) < 1e-12) continue;
    // Pixel centres are at integer + 0.5 (COLMAP's convention): the rows and columns whose
    // centres the triangle's box holds.
    const int x0 = std::max(0, int(std::ceil(std::min({a.x(), b.x(), c.x()}) - 0.5)));
    const int x1 = std::min(width - 1, int(std::floor(std::max({a.x(), b.x(), c.x()}) - 0.5)));
    const int y0 = std::max(0, int(std::ceil(std::min({a.y(), b.y(), c.y()}) - 0.5)));
    const int y1 = std::min(height - 1, int(std::floor(std::max({a.y(), b.y(), c.y()}) - 0.5)));
    for (int y = y0; y <= y1; ++y) {
      float* row = depth.ptr<float>(y);
      const double py = y + 0.5;
      for (int x = x0; x <= x1; ++x) {
        const double px = x + 0.5;
        // Barycentric weights of the pixel centre; inside when none is negative.
        const double wa = ((b.x() - px) * (c.y() - py) - (b.y() - py) * (c.x() - px)) / area;
        const double wb = ((c.x() - px) * (a.y() - py) - (c.y() - py) * (a.x() - px)) / area;
        const double wc = 1 - wa - wb;
        if (wa < 0 || wb < 0 || wc < 0) continue;
        // Depth is not linear in the image; its inverse is.
        const float z = float(1 / (wa / a.z() + wb / b.z() + wc / c.z()));
        if (z >= row[x]) continue;
        row[x] = z;
        if (faces) faces->at<int>(y, x) = int(t);
      }
    }
  }
  return depth;
}

}  // namespace mesh
