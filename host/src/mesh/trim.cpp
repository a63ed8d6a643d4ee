#include "mesh/trim.h"

#include <algorithm>
#include <stdexcept>
#include <unordered_set>

#include "cloud/neighbors.h"

namespace mesh {

std::vector<bool> unsupported_vertices(const cloud::TriangleMesh& mesh,
                                       const std::vector<Eigen::Vector3f>& points,
                                       double distance) {
  std::vector<bool> unsupported(mesh.vertices.size(), true);
  if (points.empty()) return unsupported;
  const cloud::NeighborIndex index(points);
  std::vector<uint32_t> nearest;
  std::vector<float> squared;
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    index.knn(mesh.vertices[i], 1, nearest, squared);
    unsupported[i] = squared.empty() || double(squared[0]) > distance * distance;
  }
  return unsupported;
}

namespace {

// The mesh without the triangles that use a removed vertex, and the vertices left unused.
cloud::TriangleMesh without(const cloud::TriangleMesh& mesh, const std::vector<bool>& removed) {
  cloud::TriangleMesh out;
  std::vector<int> renumbered(mesh.vertices.size(), -1);
  const auto keep = [&](int v) {
    if (renumbered[size_t(v)] < 0) {
      renumbered[size_t(v)] = int(out.vertices.size());
      out.vertices.push_back(mesh.vertices[size_t(v)]);
      if (!mesh.colors.empty()) out.colors.push_back(mesh.colors[size_t(v)]);
    }
    return renumbered[size_t(v)];
  };
  for (const Eigen::Vector3i& f : mesh.triangles) {
    if (removed[size_t(f[0])] || removed[size_t(f[1])] || removed[size_t(f[2])]) continue;
    out.triangles.emplace_back(keep(f[0]), keep(f[1]), keep(f[2]));
  }
  return out;
}

// The vertices where two holes' rims meet (more than one open edge leaves them): no fan closes
// such a hole into a manifold.
std::vector<bool> pinched_vertices(const cloud::TriangleMesh& mesh) {
  std::unordered_set<uint64_t> directed;
  const auto key = [](int a, int b) { return (uint64_t(uint32_t(a)) << 32) | uint32_t(b); };
  for (const Eigen::Vector3i& f : mesh.triangles) {
    for (int k = 0; k < 3; ++k) directed.insert(key(f[k], f[(k + 1) % 3]));
  }
  std::vector<int> rims(mesh.vertices.size(), 0);
  for (const uint64_t edge : directed) {
    const int a = int(edge >> 32), b = int(edge & 0xffffffffu);
    if (!directed.count(key(b, a))) ++rims[size_t(a)];
  }
  std::vector<bool> pinched(mesh.vertices.size());
  for (size_t v = 0; v < rims.size(); ++v) pinched[v] = rims[v] > 1;
  return pinched;
}

}  // namespace

cloud::TriangleMesh without_vertices(const cloud::TriangleMesh& mesh,
                                     const std::vector<bool>& removed) {
  if (removed.size() != mesh.vertices.size()) {
    throw std::invalid_argument("without_vertices: one flag per vertex");
  }
  cloud::TriangleMesh out = without(mesh, removed);
  // Each pass removes the pinches it finds and may make new ones next to them; a few suffice.
  for (int pass = 0; pass < 16; ++pass) {
    const std::vector<bool> pinched = pinched_vertices(out);
    if (std::find(pinched.begin(), pinched.end(), true) == pinched.end()) break;
    out = without(out, pinched);
  }
  return out;
}

}  // namespace mesh
