#include "mesh/vertex_colors.h"

#include <tbb/parallel_for.h>

#include <cmath>

#include "cloud/neighbors.h"

namespace mesh {

void color_from_cloud(cloud::TriangleMesh& mesh, const cloud::PointCloud& cloud, size_t k) {
  mesh.colors.clear();
  if (!cloud.has_colors() || cloud.empty()) return;
  const cloud::NeighborIndex index(cloud.points);
  mesh.colors.resize(mesh.vertices.size());
  tbb::parallel_for(size_t(0), mesh.vertices.size(), [&](size_t v) {
    std::vector<uint32_t> near;
    std::vector<float> squared;
    index.knn(mesh.vertices[v], k, near, squared);
    double sum[3] = {0, 0, 0}, weights = 0;
    for (size_t i = 0; i < near.size(); ++i) {
      const double w = 1 / (std::sqrt(double(squared[i])) + 1e-6);
      for (int c = 0; c < 3; ++c) sum[c] += w * cloud.colors[near[i]][size_t(c)];
      weights += w;
    }
    for (int c = 0; c < 3; ++c) {
      mesh.colors[v][size_t(c)] = uint8_t(std::lround(std::clamp(sum[c] / weights, 0.0, 255.0)));
    }
  });
}

}  // namespace mesh
