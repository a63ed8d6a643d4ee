#include "mesh/texture_atlas.h"

#include <Eigen/Dense>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>

#include "mesh/depth_buffer.h"

namespace mesh {
namespace {

struct Choice {
  double score = 0;                        // 0: no view sees the face
  std::array<Eigen::Vector2d, 3> corners;  // in that view's image, pixels
  int view = -1;
};

cv::Vec3b bilinear(const cv::Mat& image, double x, double y) {
  x = std::clamp(x - 0.5, 0.0, image.cols - 1.001);  // pixel centres at +0.5
  y = std::clamp(y - 0.5, 0.0, image.rows - 1.001);
  const int x0 = int(x), y0 = int(y);
  const double fx = x - x0, fy = y - y0;
  const int x1 = std::min(x0 + 1, image.cols - 1), y1 = std::min(y0 + 1, image.rows - 1);
  cv::Vec3b out;
  for (int c = 0; c < 3; ++c) {
    const double top =
        (1 - fx) * image.at<cv::Vec3b>(y0, x0)[c] + fx * image.at<cv::Vec3b>(y0, x1)[c];
    const double bottom =
        (1 - fx) * image.at<cv::Vec3b>(y1, x0)[c] + fx * image.at<cv::Vec3b>(y1, x1)[c];
    out[c] = uint8_t(std::lround((1 - fy) * top + fy * bottom));
  }
  return out;
}

}  // namespace

TexturedMesh texture_atlas(const cloud::TriangleMesh& mesh, const std::vector<ColorView>& views,
                           const AtlasOptions& options) {
  const size_t faces = mesh.triangles.size();
  std::vector<Choice> best(faces);
  for (size_t v = 0; v < views.size(); ++v) {
    const ColorView& view = views[v];
    cv::Mat depth;  // the nearest depth within a pixel, as view_colors.cpp takes it
    cv::erode(depth_buffer(mesh, view.projection, view.image.cols, view.image.rows), depth,
              cv::Mat::ones(3, 3, CV_8U));
    const cv::Mat sharp = image_sharpness(view.image);
    const Eigen::Vector3d centre =
        -view.projection.leftCols<3>().inverse() * view.projection.col(3);
    for (size_t t = 0; t < faces; ++t) {
      const Eigen::Vector3i& f = mesh.triangles[t];
      Choice here;
      here.view = int(v);
      bool inside = true;
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d p = mesh.vertices[size_t(f[k])].cast<double>();
        mean += p / 3;
        const Eigen::Vector3d h = view.projection * p.homogeneous();
        here.corners[size_t(k)] = h.head<2>() / h.z();
        inside = inside && h.z() > 0 && here.corners[size_t(k)].x() >= 0 &&
                 here.corners[size_t(k)].y() >= 0 &&
                 here.corners[size_t(k)].x() < view.image.cols &&
                 here.corners[size_t(k)].y() < view.image.rows;
      }
      if (!inside) continue;
      const Eigen::Vector3d h = view.projection * mean.homogeneous();
      const int x = int(h.x() / h.z()), y = int(h.y() / h.z());
      if (h.z() > depth.at<float>(y, x) * (1 + options.depth_slack)) continue;  // occluded
      const Eigen::Vector3d a = mesh.vertices[size_t(f[0])].cast<double>();
      const Eigen::Vector3d normal = (mesh.vertices[size_t(f[1])].cast<double>() - a)
                                         .cross(mesh.vertices[size_t(f[2])].cast<double>() - a)
                                         .normalized();
      const double facing = normal.dot((centre - mean).normalized());
      if (!(facing >= options.min_facing)) continue;
      here.score = facing * facing * (1e-3 + sharp.at<float>(y, x));
      if (here.score > best[t].score) best[t] = here;
    }
  }

  TexturedMesh out;
  out.mesh = mesh;
  const int s = std::max(4, options.cell);
  const size_t cells = (faces + 1) / 2;
  const int columns = std::max(1, int(std::ceil(std::sqrt(double(cells)))));
  const int rows = std::max(1, int((cells + size_t(columns) - 1) / size_t(columns)));
  out.atlas = cv::Mat(rows * s, columns * s, CV_8UC3, cv::Scalar(128, 128, 128));
  out.uv.resize(3 * faces);
  for (size_t t = 0; t < faces; ++t) {
    const int cell = int(t / 2);
    const double x0 = (cell % columns) * s, y0 = (cell / columns) * s;
    // The cell's two halves either side of its anti-diagonal (the upper one: pixels i + j <=
    // s - 2), each face's corners 1.5 pixels inside its half, so that the bilinear sampling of a
    // renderer at a corner reads only the face's own texels.
    const bool upper = t % 2 == 0;
    const double far = s - 3.0;
    std::array<Eigen::Vector2d, 3> dst = {Eigen::Vector2d(1.5, 1.5), Eigen::Vector2d(far, 1.5),
                                          Eigen::Vector2d(1.5, far)};
    for (Eigen::Vector2d& d : dst) {
      if (!upper) d = Eigen::Vector2d(s, s) - d;
      d += Eigen::Vector2d(x0, y0);
    }
    for (int k = 0; k < 3; ++k) {
      out.uv[3 * t + size_t(k)] = Eigen::Vector2f(float(dst[size_t(k)].x() / out.atlas.cols),
                                                  float(dst[size_t(k)].y() / out.atlas.rows));
    }
    const Choice& c = best[t];
    cv::Vec3b fill(128, 128, 128);
    if (!mesh.colors.empty()) {
      for (int ch = 0; ch < 3; ++ch) {
        int sum = 0;
        for (int k = 0; k < 3; ++k) sum += mesh.colors[size_t(mesh.triangles[t][k])][size_t(ch)];
        fill[2 - ch] = uint8_t(sum / 3);  // RGB in the mesh, BGR in the atlas
      }
    }
    // The affine map from the atlas half to the view's image, through the barycentric
    // coordinates of the three corners.
    Eigen::Matrix3d from_atlas;
    from_atlas << dst[0].x(), dst[1].x(), dst[2].x(), dst[0].y(), dst[1].y(), dst[2].y(), 1, 1, 1;
    const Eigen::Matrix3d to_barycentric = from_atlas.inverse();
    for (int y = int(y0); y < int(y0) + s; ++y) {
      for (int x = int(x0); x < int(x0) + s; ++x) {
        const bool in_upper = (x - int(x0)) + (y - int(y0)) <= s - 2;
        if (in_upper != upper) continue;
        if (c.score <= 0) {
          out.atlas.at<cv::Vec3b>(y, x) = fill;
          continue;
        }
        const Eigen::Vector3d w = to_barycentric * Eigen::Vector3d(x + 0.5, y + 0.5, 1);
        const Eigen::Vector2d src = w[0] * c.corners[0] + w[1] * c.corners[1] + w[2] * c.corners[2];
        out.atlas.at<cv::Vec3b>(y, x) = bilinear(views[size_t(c.view)].image, src.x(), src.y());
      }
    }
    out.faces_from_views += c.score > 0;
  }
  return out;
}

}  // namespace mesh
