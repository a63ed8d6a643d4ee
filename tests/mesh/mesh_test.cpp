// The mesh library on shapes with known answers: the Poisson surface of a sphere and of a box is
// closed, one part, within 2 % of their volume, the box's faces flat; a box seen from above only
// is closed flat at the platter's top; the lighter copy keeps the surface closed; colours come from
// the cloud; degenerate clouds are refused with a clear error.
#include <gtest/gtest.h>

#include <cmath>

#include "mesh/flat_bottom.h"
#include "mesh/poisson.h"
#include "mesh/simplify.h"
#include "mesh/topology.h"
#include "mesh/vertex_colors.h"
#include "shapes.h"

namespace {

using mesh_test::box_cloud;
using mesh_test::sphere_cloud;

cloud::TriangleMesh surface_of(const cloud::PointCloud& cloud) {
  return mesh::largest_component(mesh::poisson_surface(cloud, {}).mesh);
}

TEST(Topology, CountsOpenEdgesPartsAndTheVolumeOfATetrahedron) {
  cloud::TriangleMesh tetra;
  tetra.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  tetra.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  mesh::Topology t = mesh::topology(tetra);
  EXPECT_TRUE(t.watertight());
  EXPECT_EQ(t.components, 1u);
  EXPECT_NEAR(t.volume, 1.0 / 6, 1e-9);
  tetra.triangles.pop_back();
  t = mesh::topology(tetra);
  EXPECT_FALSE(t.watertight());
  EXPECT_EQ(t.open_edges, 3u);
  // The hole closed again by a fan: closed, the same volume, one vertex more.
  size_t holes = 0;
  const cloud::TriangleMesh closed = mesh::with_holes_closed(tetra, &holes);
  EXPECT_EQ(holes, 1u);
  EXPECT_EQ(closed.vertices.size(), 5u);
  EXPECT_TRUE(mesh::topology(closed).watertight());
  EXPECT_NEAR(mesh::topology(closed).volume, 1.0 / 6, 1e-6);
  // A vertex given twice: the copies merged, the mesh closed.
  cloud::TriangleMesh split = tetra;
  split.vertices.push_back(split.vertices[3]);
  split.triangles.emplace_back(1, 2, 4);
  EXPECT_FALSE(mesh::topology(split).watertight());
  EXPECT_TRUE(mesh::topology(mesh::welded(split)).watertight());
  // A second tetrahedron apart: two parts; the largest kept, renumbered.
  cloud::TriangleMesh two;
  two.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {5, 0, 0}, {6, 0, 0}, {5, 1, 0}};
  two.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}, {4, 5, 6}};
  EXPECT_EQ(mesh::topology(two).components, 2u);
  const cloud::TriangleMesh largest = mesh::largest_component(two);
  EXPECT_EQ(largest.triangles.size(), 4u);
  EXPECT_EQ(largest.vertices.size(), 4u);
}

TEST(Poisson, SphereIsClosedOnePartWithinTwoPercentOfItsVolume) {
  const float radius = 30;
  const cloud::PointCloud cloud = sphere_cloud(radius, {5, -3, 40}, 20000);
  const mesh::PoissonResult result = mesh::poisson_surface(cloud, {});
  EXPECT_GE(result.depth, 6);
  EXPECT_NEAR(result.spacing, std::sqrt(4 * M_PI * radius * radius / 20000), 0.3);
  const cloud::TriangleMesh surface = mesh::largest_component(result.mesh);
  const mesh::Topology t = mesh::topology(surface);
  EXPECT_TRUE(t.watertight()) << t.open_edges << " open, " << t.non_manifold_edges
                              << " non-manifold";
  EXPECT_EQ(t.components, 1u);
  const double volume = 4.0 / 3 * M_PI * std::pow(radius, 3);
  EXPECT_NEAR(t.volume, volume, 0.02 * volume);
  for (const Eigen::Vector3f& v : surface.vertices) {
    ASSERT_NEAR((v - Eigen::Vector3f(5, -3, 40)).norm(), radius, 0.02 * radius);
  }
}

TEST(Poisson, BoxIsClosedWithinTwoPercentOfItsVolumeAndItsFacesAreFlat) {
  const Eigen::Vector3f size(80, 60, 70);
  const cloud::TriangleMesh surface = surface_of(box_cloud(size, 0.8f, true));
  const mesh::Topology t = mesh::topology(surface);
  EXPECT_TRUE(t.watertight());
  const double volume = double(size.prod());
  EXPECT_NEAR(t.volume, volume, 0.02 * volume);
  size_t on_top = 0;
  for (const Eigen::Vector3f& v : surface.vertices) {
    if (std::abs(v.x()) < 30 && std::abs(v.y()) < 20 && v.z() > 60) {
      ++on_top;
      EXPECT_NEAR(v.z(), 70, 0.3) << "the top face is flat";
    }
  }
  EXPECT_GT(on_top, 100u);
}

// The cameras never see the box's bottom: the support laid on the top closes it there, flat.
TEST(FlatBottom, ClosesWhatStandsOnThePlatterFlatAtItsTop) {
  const Eigen::Vector3f size(80, 60, 70);
  const cloud::PointCloud seen = box_cloud(size, 0.8f, false);
  const double spacing = mesh::point_spacing(seen);
  const cloud::PointCloud support = mesh::bottom_support(seen, spacing, {});
  // The foot's outline filled: about the box's footprint, one point per cell.
  EXPECT_NEAR(double(support.size()), size.x() * size.y() / (spacing * spacing),
              0.1 * size.x() * size.y() / (spacing * spacing));
  for (const Eigen::Vector3f& p : support.points) {
    ASSERT_EQ(p.z(), 0);
    ASSERT_LE(std::abs(p.x()), size.x() / 2 + 2 * spacing);
  }
  cloud::PointCloud oriented = seen;
  oriented.colors.clear();
  oriented.points.insert(oriented.points.end(), support.points.begin(), support.points.end());
  oriented.normals.insert(oriented.normals.end(), support.normals.begin(), support.normals.end());
  cloud::TriangleMesh surface = surface_of(oriented);
  mesh::flatten_below_top(surface);
  const mesh::Topology t = mesh::topology(surface);
  EXPECT_TRUE(t.watertight());
  EXPECT_EQ(t.components, 1u);
  const double volume = double(size.prod());
  EXPECT_NEAR(t.volume, volume, 0.02 * volume);
  float lowest = INFINITY;
  for (const Eigen::Vector3f& v : surface.vertices) lowest = std::min(lowest, v.z());
  EXPECT_EQ(lowest, 0.0f);

  // Without the support the surface bulges through the platter, where nothing was seen.
  const cloud::TriangleMesh open = surface_of(seen);
  float open_lowest = INFINITY;
  for (const Eigen::Vector3f& v : open.vertices) open_lowest = std::min(open_lowest, v.z());
  EXPECT_LT(open_lowest, -2.0f);
}

TEST(Simplify, KeepsTheSphereClosedAtTheTargetSize) {
  cloud::TriangleMesh surface = surface_of(sphere_cloud(30, {0, 0, 0}, 20000));
  mesh::color_from_cloud(surface, sphere_cloud(30, {0, 0, 0}, 20000));
  ASSERT_GT(surface.triangles.size(), 5000u);
  const cloud::TriangleMesh light = mesh::simplified(surface, 2000);
  EXPECT_LE(light.triangles.size(), 2000u);
  EXPECT_GT(light.triangles.size(), 1000u);
  EXPECT_EQ(light.colors.size(), light.vertices.size());
  const mesh::Topology t = mesh::topology(light);
  EXPECT_TRUE(t.watertight());
  EXPECT_NEAR(t.volume, mesh::topology(surface).volume, 0.02 * mesh::topology(surface).volume);
  EXPECT_EQ(mesh::simplified(light, 1000000).triangles.size(), light.triangles.size());
}

// Each vertex takes the colour of the cloud around it: red one side, blue the other.
TEST(VertexColors, ComeFromTheNearestPoints) {
  cloud::PointCloud cloud = sphere_cloud(30, {0, 0, 0}, 5000);
  for (size_t i = 0; i < cloud.size(); ++i) {
    cloud.colors[i] = cloud.points[i].x() > 0 ? cloud::Color{255, 0, 0} : cloud::Color{0, 0, 255};
  }
  cloud::TriangleMesh surface = surface_of(cloud);
  mesh::color_from_cloud(surface, cloud);
  ASSERT_EQ(surface.colors.size(), surface.vertices.size());
  for (size_t v = 0; v < surface.vertices.size(); ++v) {
    if (std::abs(surface.vertices[v].x()) < 3) continue;  // the seam blends
    const bool red = surface.vertices[v].x() > 0;
    EXPECT_EQ(surface.colors[v][0], red ? 255 : 0);
    EXPECT_EQ(surface.colors[v][2], red ? 0 : 255);
  }
  cloud.colors.clear();
  mesh::color_from_cloud(surface, cloud);
  EXPECT_TRUE(surface.colors.empty());
}

TEST(Poisson, DegenerateCloudsGetAClearError) {
  const auto message = [](const cloud::PointCloud& cloud) {
    try {
      mesh::poisson_surface(cloud, {});
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({}).find("normals"), std::string::npos);
  cloud::PointCloud ten = sphere_cloud(30, {0, 0, 0}, 10);
  EXPECT_NE(message(ten).find("at least 100 points"), std::string::npos);
  cloud::PointCloud same;
  for (int i = 0; i < 200; ++i) {
    same.points.emplace_back(1, 2, 3);
    same.normals.emplace_back(0, 0, 1);
  }
  EXPECT_NE(message(same).find("coincide"), std::string::npos);
  // A flat disc has no inside: Poisson gives a thin closed shell around it, no crash.
  cloud::PointCloud disc;
  for (int i = 0; i < 2000; ++i) {
    const float r = 40 * std::sqrt(float(i) / 2000), a = 2.4f * float(i);
    disc.points.emplace_back(r * std::cos(a), r * std::sin(a), 0);
    disc.normals.emplace_back(0, 0, 1);
  }
  const cloud::TriangleMesh shell = surface_of(disc);
  EXPECT_LT(std::abs(mesh::topology(shell).volume), 0.1 * M_PI * 40 * 40 * 40);
}

}  // namespace
