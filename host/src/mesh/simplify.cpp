#include "mesh/simplify.h"

#include <meshoptimizer.h>

namespace mesh {

cloud::TriangleMesh simplified(const cloud::TriangleMesh& mesh, size_t max_triangles) {
  if (mesh.triangles.size() <= max_triangles) return mesh;
  std::vector<unsigned int> indices;
  indices.reserve(mesh.triangles.size() * 3);
  for (const Eigen::Vector3i& f : mesh.triangles) {
    for (int k = 0; k < 3; ++k) indices.push_back(unsigned(f[k]));
  }
  std::vector<unsigned int> kept(indices.size());
  // target_error is relative to the mesh's extent: 1 lets the triangle count decide.
  const size_t count = meshopt_simplify(
      kept.data(), indices.data(), indices.size(), mesh.vertices[0].data(), mesh.vertices.size(),
      sizeof(Eigen::Vector3f), max_triangles * 3, 1.0f, 0, nullptr);
  kept.resize(count);
  std::vector<unsigned int> remap(mesh.vertices.size());
  const size_t vertices = meshopt_optimizeVertexFetchRemap(remap.data(), kept.data(), kept.size(),
                                                           mesh.vertices.size());
  cloud::TriangleMesh out;
  out.vertices.resize(vertices);
  if (!mesh.colors.empty()) out.colors.resize(vertices);
  for (size_t v = 0; v < mesh.vertices.size(); ++v) {
    if (remap[v] == ~0u) continue;
    out.vertices[remap[v]] = mesh.vertices[v];
    if (!mesh.colors.empty()) out.colors[remap[v]] = mesh.colors[v];
  }
  for (size_t i = 0; i + 2 < kept.size(); i += 3) {
    out.triangles.emplace_back(int(remap[kept[i]]), int(remap[kept[i + 1]]),
                               int(remap[kept[i + 2]]));
  }
  return out;
}

}  // namespace mesh
