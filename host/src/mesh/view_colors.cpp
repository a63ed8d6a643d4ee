#include "mesh/view_colors.h"

#include <Eigen/Dense>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>

#include "mesh/depth_buffer.h"

namespace mesh {

namespace {

// Area-weighted vertex normals, outward for counter-clockwise triangles.
std::vector<Eigen::Vector3d> vertex_normals(const cloud::TriangleMesh& mesh) {
  std::vector<Eigen::Vector3d> normals(mesh.vertices.size(), Eigen::Vector3d::Zero());
  for (const Eigen::Vector3i& f : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[size_t(f[0])].cast<double>();
    const Eigen::Vector3d n = (mesh.vertices[size_t(f[1])].cast<double>() - a)
                                  .cross(mesh.vertices[size_t(f[2])].cast<double>() - a);
    for (int k = 0; k < 3; ++k) normals[size_t(f[k])] += n;
  }
  for (Eigen::Vector3d& n : normals) n.normalize();
  return normals;
}

struct Candidate {
  double score = 0;
  cv::Vec3b bgr;
};

}  // namespace

cv::Mat image_sharpness(const cv::Mat& bgr) {
  cv::Mat gray, laplacian, magnitude;
  cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
  cv::Laplacian(gray, laplacian, CV_32F);
  cv::blur(cv::abs(laplacian), magnitude, {7, 7});
  return magnitude;
}

size_t color_from_views(cloud::TriangleMesh& mesh, const std::vector<ColorView>& views,
                        const ViewColorOptions& options) {
  if (mesh.colors.size() != mesh.vertices.size()) {
    mesh.colors.assign(mesh.vertices.size(), {128, 128, 128});
  }
  const std::vector<Eigen::Vector3d> normals = vertex_normals(mesh);
  // The best views so far of each vertex, `k` slots a vertex (a score of 0: empty).
  const size_t k = std::max<size_t>(1, options.best_views);
  std::vector<Candidate> best(mesh.vertices.size() * k);
  for (const ColorView& view : views) {
    // The nearest depth within a pixel: a vertex just beside a nearer surface's outline is not
    // taken as seen, since the photograph's pixel there may mix both.
    cv::Mat depth;
    cv::erode(depth_buffer(mesh, view.projection, view.image.cols, view.image.rows), depth,
              cv::Mat::ones(3, 3, CV_8U));
    const cv::Mat sharp = image_sharpness(view.image);
    // The camera's centre: where the projection's null space is.
    const Eigen::Matrix3d m = view.projection.leftCols<3>();
    const Eigen::Vector3d centre = -m.inverse() * view.projection.col(3);
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
      const Eigen::Vector3d p = mesh.vertices[i].cast<double>();
      const Eigen::Vector3d h = view.projection * p.homogeneous();
      if (!(h.z() > 0)) continue;
      const int x = int(std::floor(h.x() / h.z())), y = int(std::floor(h.y() / h.z()));
      if (x < 0 || y < 0 || x >= depth.cols || y >= depth.rows) continue;
      if (h.z() > depth.at<float>(y, x) * (1 + options.depth_slack)) continue;  // occluded
      const double facing = normals[i].dot((centre - p).normalized());
      if (!(facing >= options.min_facing)) continue;
      const double score = facing * facing * (1e-3 + sharp.at<float>(y, x));
      Candidate* slots = &best[i * k];
      Candidate* worst = std::min_element(
          slots, slots + k,
          [](const Candidate& a, const Candidate& b) { return a.score < b.score; });
      if (score > worst->score) *worst = {score, view.image.at<cv::Vec3b>(y, x)};
    }
  }
  size_t colored = 0;
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    std::array<double, 3> sum = {0, 0, 0};
    double weight = 0;
    for (size_t slot = 0; slot < k; ++slot) {
      const Candidate& c = best[i * k + slot];
      for (size_t channel = 0; channel < 3; ++channel)
        sum[channel] += c.score * c.bgr[int(channel)];
      weight += c.score;
    }
    if (!(weight > 0)) continue;
    // BGR in the image, RGB in the mesh.
    for (size_t channel = 0; channel < 3; ++channel) {
      mesh.colors[i][2 - channel] = uint8_t(std::lround(sum[channel] / weight));
    }
    ++colored;
  }
  return colored;
}

}  // namespace mesh
