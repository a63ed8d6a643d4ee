// The STL checks on meshes whose answer is known: a closed cube, the same cube with a facet
// missing or flipped, a two-cube solid sharing an edge, a toothed prism, and STL files on disk.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "stl_mesh.h"

namespace {

using mechanics::Mesh;
using mechanics::Vec3;

// The twelve outward-facing triangles of an axis-aligned box.
void add_box(Mesh* m, const Vec3& lo, const Vec3& hi) {
  auto p = [&](int i) {
    return Vec3{i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2]};
  };
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    mechanics::add_triangle(m, p(q[0]), p(q[1]), p(q[2]));
    mechanics::add_triangle(m, p(q[0]), p(q[2]), p(q[3]));
  }
}

TEST(StlMesh, ClosedBoxIsAManifoldWithItsVolume) {
  Mesh m;
  add_box(&m, {0, 0, 0}, {2, 3, 4});
  const auto r = mechanics::check_manifold(m);
  EXPECT_TRUE(r.closed_manifold()) << r.summary();
  EXPECT_NEAR(r.volume, 24.0, 1e-9);
  EXPECT_EQ(m.vertices.size(), 8u);
}

TEST(StlMesh, MissingFacetLeavesOpenEdges) {
  Mesh m;
  add_box(&m, {0, 0, 0}, {1, 1, 1});
  m.triangles.pop_back();
  const auto r = mechanics::check_manifold(m);
  EXPECT_FALSE(r.closed_manifold());
  EXPECT_EQ(r.open_edges, 3u);
}

TEST(StlMesh, FlippedFacetIsCaught) {
  Mesh m;
  add_box(&m, {0, 0, 0}, {1, 1, 1});
  std::swap(m.triangles[0][1], m.triangles[0][2]);
  EXPECT_FALSE(mechanics::check_manifold(m).closed_manifold());
}

TEST(StlMesh, InsideOutBoxHasNegativeVolume) {
  Mesh m;
  add_box(&m, {0, 0, 0}, {1, 1, 1});
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  const auto r = mechanics::check_manifold(m);
  EXPECT_EQ(r.open_edges + r.overused_edges, 0u);
  EXPECT_LT(r.volume, 0);
  EXPECT_FALSE(r.closed_manifold());
}

TEST(StlMesh, BoxesTouchingAlongAnEdgeAreNotAManifold) {
  Mesh m;
  add_box(&m, {0, 0, 0}, {1, 1, 1});
  add_box(&m, {1, 1, 0}, {2, 2, 1});
  EXPECT_GT(mechanics::check_manifold(m).overused_edges, 0u);
}

// A prism whose outline has `teeth` rectangular-ish teeth on a circle of radius 10.
Mesh toothed_prism(int teeth) {
  Mesh m;
  std::vector<Vec3> ring;
  for (int t = 0; t < teeth; ++t) {
    for (int k = 0; k < 4; ++k) {
      const double a = 2 * M_PI * (t + k * 0.25) / teeth;
      const double r = k == 1 || k == 2 ? 11.5 : 10.0;  // two tip corners, two root corners
      ring.push_back({r * std::cos(a), r * std::sin(a), 0});
    }
  }
  const Vec3 top{0, 0, 5}, bottom{0, 0, 0};
  for (size_t i = 0; i < ring.size(); ++i) {
    const Vec3 a = ring[i], b = ring[(i + 1) % ring.size()];
    const Vec3 a5{a[0], a[1], 5}, b5{b[0], b[1], 5};
    mechanics::add_triangle(&m, bottom, b, a);
    mechanics::add_triangle(&m, top, a5, b5);
    mechanics::add_triangle(&m, a, b, b5);
    mechanics::add_triangle(&m, a, b5, a5);
  }
  return m;
}

TEST(StlMesh, CountsTheTeethOfAGear) {
  for (int teeth : {7, 16, 96}) {
    const Mesh m = toothed_prism(teeth);
    EXPECT_TRUE(mechanics::check_manifold(m).closed_manifold());
    EXPECT_EQ(mechanics::count_teeth(m, 0.5), teeth);
  }
}

TEST(StlMesh, ReadsAsciiAndBinaryStlAlike) {
  const std::string dir = ::testing::TempDir();
  {
    std::ofstream a(dir + "/tri.stl");
    a << "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
         "endloop\nendfacet\nendsolid t\n";
  }
  {
    std::ofstream b(dir + "/tri_bin.stl", std::ios::binary);
    const std::string header(80, ' ');
    b.write(header.data(), 80);
    const uint32_t n = 1;
    b.write(reinterpret_cast<const char*>(&n), 4);
    const float f[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0};
    b.write(reinterpret_cast<const char*>(f), sizeof f);
    const uint16_t attr = 0;
    b.write(reinterpret_cast<const char*>(&attr), 2);
  }
  for (const char* name : {"/tri.stl", "/tri_bin.stl"}) {
    const Mesh m = mechanics::read_stl(dir + name);
    ASSERT_EQ(m.triangles.size(), 1u) << name;
    EXPECT_EQ(mechanics::bounding_box(m).max[1], 1.0) << name;
  }
  std::ofstream(dir + "/bad.stl") << "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0\n";
  EXPECT_THROW(mechanics::read_stl(dir + "/bad.stl"), std::runtime_error);
  EXPECT_THROW(mechanics::read_stl(dir + "/none.stl"), std::runtime_error);
}

}  // namespace
