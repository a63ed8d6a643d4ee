// Trimming Poisson's surface: where no point of the cloud holds it (a cap no camera saw) and where
// the views' masks see empty space (the visual hull of a sphere seen from a ring of cameras).
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "mesh/poisson.h"
#include "mesh/topology.h"
#include "mesh/trim.h"
#include "mesh/visual_hull.h"
#include "shapes.h"

namespace {

size_t count(const std::vector<bool>& flags) {
  return size_t(std::count(flags.begin(), flags.end(), true));
}

TEST(Trim, WithoutVerticesDropsTheirTrianglesAndTheVerticesLeftUnused) {
  cloud::TriangleMesh tetra;
  tetra.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  tetra.colors = {{{1, 1, 1}}, {{2, 2, 2}}, {{3, 3, 3}}, {{4, 4, 4}}};
  tetra.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  const cloud::TriangleMesh out = mesh::without_vertices(tetra, {false, false, false, true});
  ASSERT_EQ(out.triangles.size(), 1u);
  ASSERT_EQ(out.vertices.size(), 3u);
  ASSERT_EQ(out.colors.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    const int v = out.triangles[0][k];
    EXPECT_EQ(out.vertices[size_t(v)], tetra.vertices[size_t(tetra.triangles[0][k])]);
    EXPECT_EQ(out.colors[size_t(v)], tetra.colors[size_t(tetra.triangles[0][k])]);
  }
  EXPECT_THROW(mesh::without_vertices(tetra, {true}), std::invalid_argument);
}

// A sphere whose cap beyond x = 12 no camera saw: Poisson closes over it with a guess, a dome
// away from every point. Trimmed there (and only there) and closed again, the mesh is closed, one
// part, and nothing of the guess is left beyond the cut.
TEST(Trim, TheSurfaceOverAnUnseenCapIsCutAndClosedAgain) {
  const float radius = 30;
  const Eigen::Vector3f centre(0, 0, 30);
  cloud::PointCloud seen;
  const cloud::PointCloud sphere = mesh_test::sphere_cloud(radius, centre, 8000);
  for (size_t i = 0; i < sphere.size(); ++i) {
    if (sphere.points[i].x() > 12) continue;
    seen.points.push_back(sphere.points[i]);
    seen.normals.push_back(sphere.normals[i]);
  }
  const mesh::PoissonResult surface = mesh::poisson_surface(seen, {});
  const cloud::TriangleMesh closed = mesh::largest_component(surface.mesh);
  const std::vector<bool> far =
      mesh::unsupported_vertices(closed, seen.points, 4 * surface.spacing);
  ASSERT_GT(count(far), 0u) << "Poisson closed the cap with nothing far from the cloud";
  for (size_t i = 0; i < far.size(); ++i) {
    if (far[i]) {
      EXPECT_GT(closed.vertices[i].x(), 12 - 4 * surface.spacing) << i;
    }
  }
  const cloud::TriangleMesh trimmed = mesh::with_holes_closed(
      mesh::largest_component(mesh::without_vertices(closed, far)), nullptr);
  EXPECT_TRUE(mesh::topology(trimmed).watertight());
  EXPECT_EQ(mesh::topology(trimmed).components, 1u);
  float furthest_x = -1e9f;
  for (const Eigen::Vector3f& v : trimmed.vertices) furthest_x = std::max(furthest_x, v.x());
  EXPECT_LT(furthest_x, 12 + 4 * surface.spacing);
}

// A ring of 12 cameras 300 mm from a sphere of 30 mm radius, 120 mm above it, each mask the
// sphere's silhouette (the hull of its projected points: a sphere is convex).
struct Ring {
  std::vector<mesh::HullView> views;
  Ring(const Eigen::Vector3f& centre, float radius) {
    Eigen::Matrix3d k;
    k << 500, 0, 320, 0, 500, 240, 0, 0, 1;
    const cloud::PointCloud sphere = mesh_test::sphere_cloud(radius, centre, 4000);
    for (int i = 0; i < 12; ++i) {
      const double a = 2 * M_PI * i / 12;
      const Eigen::Vector3d eye(300 * std::cos(a), 300 * std::sin(a), 120);
      const Eigen::Vector3d z = (centre.cast<double>() - eye).normalized();
      const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
      Eigen::Matrix3d r;
      r << x.transpose(), z.cross(x).transpose(), z.transpose();
      Eigen::Matrix<double, 3, 4> pose;
      pose << r, -r * eye;
      mesh::HullView view{k * pose, cv::Mat::zeros(480, 640, CV_8U)};
      std::vector<cv::Point> pixels;
      for (const Eigen::Vector3f& p : sphere.points) {
        const Eigen::Vector3d h = view.projection * p.cast<double>().homogeneous();
        pixels.emplace_back(int(std::lround(h.x() / h.z())), int(std::lround(h.y() / h.z())));
      }
      std::vector<cv::Point> hull;
      cv::convexHull(pixels, hull);
      cv::fillConvexPoly(view.mask, hull, 255);
      views.push_back(view);
    }
  }
};

TEST(VisualHull, WhatTheMasksSeeEmptyIsOutsideAndTheObjectIsNot) {
  const Eigen::Vector3f centre(0, 0, 30);
  const Ring ring(centre, 30);
  const cloud::PointCloud surface = mesh_test::sphere_cloud(30, centre, 3000);
  EXPECT_EQ(count(mesh::outside_visual_hull(surface.points, ring.views, {})), 0u);
  // A shell 10 mm out, and the centre.
  std::vector<Eigen::Vector3f> shell;
  for (size_t i = 0; i < surface.size(); ++i) shell.push_back(centre + surface.normals[i] * 40);
  EXPECT_EQ(count(mesh::outside_visual_hull(shell, ring.views, {})), shell.size());
  EXPECT_EQ(count(mesh::outside_visual_hull({centre}, ring.views, {})), 0u);
  // One view's mask that misses the object does not cut it; with one view enough, it does.
  Ring blind = ring;
  blind.views[0].mask.setTo(0);
  EXPECT_EQ(count(mesh::outside_visual_hull(surface.points, blind.views, {})), 0u);
  mesh::HullOptions one_view;
  one_view.min_views = 1;
  EXPECT_GT(count(mesh::outside_visual_hull(surface.points, blind.views, one_view)),
            surface.size() / 2);
  // Behind every camera, or outside every image: no view has a say.
  Ring turned = ring;
  for (mesh::HullView& view : turned.views) view.projection.row(2) *= -1;
  EXPECT_EQ(count(mesh::outside_visual_hull(shell, turned.views, {})), 0u);
}

}  // namespace
