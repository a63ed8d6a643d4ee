// Colours from the photographs: the depth buffer against squares at known depths, and a sphere
// photographed from a ring of cameras (ray-cast here, independently of the mesh) with a small
// sphere hiding part of it from one view and one view blurred and tinted: each vertex takes the
// colour of the views that see it, never the occluder's nor the blurred view's.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <limits>

#include "mesh/depth_buffer.h"
#include "mesh/poisson.h"
#include "mesh/topology.h"
#include "mesh/view_colors.h"
#include "shapes.h"

namespace {

using Projection = Eigen::Matrix<double, 3, 4>;

TEST(DepthBuffer, TheNearestTriangleAtEachPixelCentre) {
  cloud::TriangleMesh squares;
  for (const auto& [half, z] : {std::pair{50.0f, 100.0f}, std::pair{10.0f, 50.0f}}) {
    const int base = int(squares.vertices.size());
    squares.vertices.insert(
        squares.vertices.end(),
        {{-half, -half, z}, {half, -half, z}, {half, half, z}, {-half, half, z}});
    squares.triangles.push_back({base, base + 1, base + 2});
    squares.triangles.push_back({base, base + 2, base + 3});
  }
  // A triangle with a corner behind the camera draws nothing.
  squares.vertices.insert(squares.vertices.end(), {{0, 0, -5}, {1, 0, 5}, {0, 1, 5}});
  squares.triangles.push_back({8, 9, 10});
  Projection camera;
  camera << 100, 0, 50, 0, 0, 100, 50, 0, 0, 0, 1, 0;  // f 100, 100x100, at the origin
  const cv::Mat depth = mesh::depth_buffer(squares, camera, 100, 100);
  EXPECT_FLOAT_EQ(depth.at<float>(50, 50), 50);  // the near square (pixels 30..70)
  EXPECT_FLOAT_EQ(depth.at<float>(5, 5), 100);
  EXPECT_FLOAT_EQ(depth.at<float>(50, 25), 100);
  Projection above = camera;
  above.col(3) = camera * Eigen::Vector4d(0, 0, 500, 0);  // the squares now 500 further
  const cv::Mat far = mesh::depth_buffer(squares, above, 100, 100);
  EXPECT_FLOAT_EQ(far.at<float>(50, 50), 550);
  EXPECT_EQ(far.at<float>(5, 5), std::numeric_limits<float>::infinity()) << "the square is smaller";
}

struct Sphere {
  Eigen::Vector3d centre;
  double radius;
};

// Red where x > 0, blue where x < 0, each in a 3 mm checker of two brightnesses (texture for the
// sharpness to see); the small sphere yellow. RGB.
cv::Vec3d scene_rgb(const Eigen::Vector3d& p, bool small) {
  const bool bright = (int(std::floor(p.y() / 3)) + int(std::floor(p.z() / 3))) % 2 == 0;
  const double f = bright ? 1.0 : 0.5;
  if (small) return {220 * f, 220 * f, 20};
  return p.x() > 0 ? cv::Vec3d(220 * f, 20, 20) : cv::Vec3d(20, 20, 220 * f);
}

// The photograph of both spheres by a camera at `eye` looking at `target`, by ray casting; BGR.
cv::Mat photograph(const Projection& projection, const Eigen::Vector3d& eye,
                   const std::vector<Sphere>& spheres) {
  cv::Mat image(480, 640, CV_8UC3, cv::Scalar(0, 0, 0));
  const Eigen::Matrix3d inverse = projection.leftCols<3>().inverse();
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      const Eigen::Vector3d ray = (inverse * Eigen::Vector3d(x + 0.5, y + 0.5, 1)).normalized();
      double nearest = std::numeric_limits<double>::infinity();
      size_t hit = spheres.size();
      for (size_t s = 0; s < spheres.size(); ++s) {
        const Eigen::Vector3d o = eye - spheres[s].centre;
        const double b = o.dot(ray), c = o.squaredNorm() - spheres[s].radius * spheres[s].radius;
        if (b * b - c < 0) continue;
        const double t = -b - std::sqrt(b * b - c);
        if (t > 0 && t < nearest) nearest = t, hit = s;
      }
      if (hit == spheres.size()) continue;
      const cv::Vec3d rgb = scene_rgb(eye + nearest * ray, hit == 1);
      image.at<cv::Vec3b>(y, x) = {uint8_t(rgb[2]), uint8_t(rgb[1]), uint8_t(rgb[0])};
    }
  }
  return image;
}

Projection look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  Eigen::Matrix3d k;
  k << 600, 0, 320, 0, 600, 240, 0, 0, 1;
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  Eigen::Matrix3d r;
  r << x.transpose(), z.cross(x).transpose(), z.transpose();
  Projection pose;
  pose << r, -r * eye;
  return k * pose;
}

TEST(ViewColors, EachVertexTakesTheColourOfTheViewsThatSeeIt) {
  const Sphere big{{0, 0, 30}, 30};
  std::vector<Eigen::Vector3d> eyes;
  for (int i = 0; i < 8; ++i) {
    const double a = 2 * M_PI * i / 8;
    eyes.emplace_back(250 * std::cos(a), 250 * std::sin(a), 110);
  }
  const Sphere small{big.centre + 0.4 * (eyes[0] - big.centre), 8};
  cloud::TriangleMesh scene = mesh::largest_component(
      mesh::poisson_surface(mesh_test::sphere_cloud(30, big.centre.cast<float>(), 6000), {}).mesh);
  const size_t big_vertices = scene.vertices.size();
  const cloud::TriangleMesh occluder = mesh::largest_component(
      mesh::poisson_surface(mesh_test::sphere_cloud(8, small.centre.cast<float>(), 1500), {}).mesh);
  for (const Eigen::Vector3i& t : occluder.triangles) {
    scene.triangles.push_back(t + Eigen::Vector3i::Constant(int(big_vertices)));
  }
  scene.vertices.insert(scene.vertices.end(), occluder.vertices.begin(), occluder.vertices.end());

  std::vector<mesh::ColorView> views;
  for (const Eigen::Vector3d& eye : eyes) {
    const Projection p = look_at(eye, big.centre);
    views.push_back({p, photograph(p, eye, {big, small})});
  }
  // View 4 blurred (as by the platter's motion) and tinted green: it must lose to the others.
  cv::GaussianBlur(views[4].image, views[4].image, {0, 0}, 4);
  views[4].image += cv::Scalar(0, 120, 0);

  const size_t colored = mesh::color_from_views(scene, views);
  size_t red = 0, blue = 0, greenish = 0, yellowish = 0, grey_below = 0, below = 0;
  for (size_t i = 0; i < big_vertices; ++i) {
    const Eigen::Vector3f& v = scene.vertices[i];
    const cloud::Color& c = scene.colors[i];
    if (v.z() < 5) {  // the underside: no camera sees it
      ++below;
      if (c == cloud::Color{128, 128, 128}) ++grey_below;
      continue;
    }
    if (v.z() < 20 || v.z() > 50) continue;  // grazing: some views see it, at a slant
    if (c[1] > 70) ++greenish;
    if (c[0] > 90 && c[1] > 90) ++yellowish;
    if (v.x() > 4 && c[0] > 2 * c[2]) ++red;
    if (v.x() < -4 && c[2] > 2 * c[0]) ++blue;
  }
  size_t right = 0, left = 0;
  for (size_t i = 0; i < big_vertices; ++i) {
    if (scene.vertices[i].z() < 20 || scene.vertices[i].z() > 50) continue;
    if (scene.vertices[i].x() > 4) ++right;
    if (scene.vertices[i].x() < -4) ++left;
  }
  EXPECT_GT(colored, big_vertices / 2);
  EXPECT_EQ(greenish, 0u) << "the blurred view's tint";
  EXPECT_EQ(yellowish, 0u) << "the occluder's colour, through it";
  EXPECT_EQ(red, right);
  EXPECT_EQ(blue, left);
  EXPECT_GT(below, 0u);
  EXPECT_EQ(grey_below, below) << "what no view sees keeps its colour";
  for (size_t i = big_vertices; i < scene.vertices.size(); ++i) {
    const cloud::Color& c = scene.colors[i];
    if (std::abs(scene.vertices[i].z() - small.centre.z()) > 4) continue;  // its equator
    EXPECT_TRUE(c[0] > 90 && c[1] > 90 && c[2] < 60) << "the occluder is yellow";
  }
}

}  // namespace
