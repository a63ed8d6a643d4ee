#include "mesh/topology.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <numeric>
#include <unordered_map>

namespace mesh {
namespace {

uint64_t edge_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (uint64_t(uint32_t(a)) << 32) | uint32_t(b);
}

struct DisjointSets {
  std::vector<size_t> parent;
  explicit DisjointSets(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  size_t find(size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void join(size_t a, size_t b) { parent[find(a)] = find(b); }
};

// Each triangle's component: triangles sharing an edge are joined.
std::vector<size_t> triangle_components(const cloud::TriangleMesh& mesh) {
  DisjointSets sets(mesh.triangles.size());
  std::unordered_map<uint64_t, size_t> first;
  first.reserve(mesh.triangles.size() * 3);
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Eigen::Vector3i& f = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const auto [it, added] = first.emplace(edge_key(f[k], f[(k + 1) % 3]), t);
      if (!added) sets.join(t, it->second);
    }
  }
  std::vector<size_t> component(mesh.triangles.size());
  for (size_t t = 0; t < component.size(); ++t) component[t] = sets.find(t);
  return component;
}

// The triangles whose flag is set, with only the vertices they use.
cloud::TriangleMesh select_triangles(const cloud::TriangleMesh& mesh,
                                     const std::vector<uint8_t>& keep) {
  cloud::TriangleMesh out;
  std::vector<int> index(mesh.vertices.size(), -1);
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (!keep[t]) continue;
    Eigen::Vector3i f;
    for (int k = 0; k < 3; ++k) {
      int& v = index[size_t(mesh.triangles[t][k])];
      if (v < 0) {
        v = int(out.vertices.size());
        out.vertices.push_back(mesh.vertices[size_t(mesh.triangles[t][k])]);
        if (!mesh.colors.empty()) out.colors.push_back(mesh.colors[size_t(mesh.triangles[t][k])]);
      }
      f[k] = v;
    }
    out.triangles.push_back(f);
  }
  return out;
}

}  // namespace

Topology topology(const cloud::TriangleMesh& mesh) {
  Topology t;
  t.vertices = mesh.vertices.size();
  t.triangles = mesh.triangles.size();
  std::unordered_map<uint64_t, int> uses;
  uses.reserve(t.triangles * 3);
  for (const Eigen::Vector3i& f : mesh.triangles) {
    for (int k = 0; k < 3; ++k) ++uses[edge_key(f[k], f[(k + 1) % 3])];
    const Eigen::Vector3d a = mesh.vertices[size_t(f[0])].cast<double>();
    const Eigen::Vector3d b = mesh.vertices[size_t(f[1])].cast<double>();
    const Eigen::Vector3d c = mesh.vertices[size_t(f[2])].cast<double>();
    t.volume += a.dot(b.cross(c)) / 6;
    t.area += (b - a).cross(c - a).norm() / 2;
  }
  for (const auto& [edge, count] : uses) {
    t.open_edges += count == 1;
    t.non_manifold_edges += count > 2;
  }
  std::vector<size_t> component = triangle_components(mesh);
  std::sort(component.begin(), component.end());
  t.components = size_t(std::unique(component.begin(), component.end()) - component.begin());
  return t;
}

cloud::TriangleMesh welded(const cloud::TriangleMesh& mesh) {
  struct Hash {
    size_t operator()(const Eigen::Vector3f& p) const {
      size_t h = 0;
      for (int k = 0; k < 3; ++k) h = h * 1000003u ^ std::hash<float>()(p[k]);
      return h;
    }
  };
  std::unordered_map<Eigen::Vector3f, int, Hash> first;
  std::vector<int> index(mesh.vertices.size());
  cloud::TriangleMesh out;
  for (size_t v = 0; v < mesh.vertices.size(); ++v) {
    const auto [it, added] = first.emplace(mesh.vertices[v], int(out.vertices.size()));
    if (added) {
      out.vertices.push_back(mesh.vertices[v]);
      if (!mesh.colors.empty()) out.colors.push_back(mesh.colors[v]);
    }
    index[v] = it->second;
  }
  for (const Eigen::Vector3i& f : mesh.triangles) {
    const Eigen::Vector3i g(index[size_t(f[0])], index[size_t(f[1])], index[size_t(f[2])]);
    if (g[0] != g[1] && g[1] != g[2] && g[0] != g[2]) out.triangles.push_back(g);
  }
  return out;
}

cloud::TriangleMesh with_holes_closed(const cloud::TriangleMesh& mesh, size_t* holes) {
  std::unordered_map<uint64_t, int> directed;  // a -> b of every triangle's edges
  const auto key = [](int a, int b) { return (uint64_t(uint32_t(a)) << 32) | uint32_t(b); };
  for (const Eigen::Vector3i& f : mesh.triangles) {
    for (int k = 0; k < 3; ++k) ++directed[key(f[k], f[(k + 1) % 3])];
  }
  // The hole's edges run against the triangles': b -> a for an a -> b that has no b -> a.
  std::unordered_multimap<int, int> next;
  for (const auto& [edge, count] : directed) {
    const int a = int(edge >> 32), b = int(edge & 0xffffffffu);
    if (!directed.count(key(b, a))) next.emplace(b, a);
  }
  cloud::TriangleMesh out = mesh;
  size_t closed = 0;
  while (!next.empty()) {
    const int start = next.begin()->first;
    std::vector<int> loop = {start};
    int at = start;
    for (;;) {
      const auto it = next.find(at);
      if (it == next.end()) break;  // a rim that does not come back: left as it is
      at = it->second;
      next.erase(it);
      if (at == start) break;
      loop.push_back(at);
    }
    if (at != start || loop.size() < 3) continue;
    Eigen::Vector3f centre = Eigen::Vector3f::Zero();
    std::array<double, 3> color = {0, 0, 0};
    for (int v : loop) {
      centre += mesh.vertices[size_t(v)];
      if (!mesh.colors.empty()) {
        for (size_t c = 0; c < 3; ++c) color[c] += mesh.colors[size_t(v)][c];
      }
    }
    const int c = int(out.vertices.size());
    out.vertices.push_back(centre / float(loop.size()));
    if (!mesh.colors.empty()) {
      cloud::Color mean;
      for (size_t k = 0; k < 3; ++k) mean[k] = uint8_t(color[k] / double(loop.size()) + 0.5);
      out.colors.push_back(mean);
    }
    for (size_t i = 0; i < loop.size(); ++i) {
      out.triangles.emplace_back(loop[i], loop[(i + 1) % loop.size()], c);
    }
    ++closed;
  }
  if (holes) *holes = closed;
  return out;
}

cloud::TriangleMesh largest_component(const cloud::TriangleMesh& mesh) {
  const std::vector<size_t> component = triangle_components(mesh);
  std::unordered_map<size_t, size_t> sizes;
  for (size_t c : component) ++sizes[c];
  size_t best = 0, best_size = 0;
  for (const auto& [c, size] : sizes) {
    if (size > best_size || (size == best_size && c < best)) best = c, best_size = size;
  }
  std::vector<uint8_t> keep(component.size());
  for (size_t t = 0; t < keep.size(); ++t) keep[t] = component[t] == best;
  return select_triangles(mesh, keep);
}

}  // namespace mesh
