// Exact distance from a point to a triangle mesh's surface (point to triangle, not to vertex), for
// judging a reconstructed cloud against a ground-truth mesh. The triangles are sampled on a
// regular barycentric grid whose spacing bounds how far any surface point lies from a sample, so
// the nearest sample (nanoflann k-d tree) bounds the search and the exact point-triangle distance
// of the few triangles within that bound gives the answer.
#pragma once

#include <Eigen/Core>

#include <memory>
#include <vector>

#include "cloud/neighbors.h"
#include "cloud/point_cloud.h"

namespace evaluation {

// Distance from `p` to the triangle (a, b, c), exact (degenerate triangles included).
double point_triangle_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                               const Eigen::Vector3d& b, const Eigen::Vector3d& c);

class MeshDistance {
 public:
  // `spacing` (mesh units; 0: 1/200 of the bounding-box diagonal) trades the index's size against
  // the candidates per query; the answer is exact either way. Throws std::invalid_argument for a
  // mesh without triangles or with an index out of range. The mesh must outlive this object.
  explicit MeshDistance(const cloud::TriangleMesh& mesh, double spacing = 0);
  ~MeshDistance();
  MeshDistance(const MeshDistance&) = delete;  // the index points into samples_
  MeshDistance& operator=(const MeshDistance&) = delete;

  double distance(const Eigen::Vector3f& p) const;

 private:
  const cloud::TriangleMesh& mesh_;
  double spacing_ = 0;  // no surface point is farther than this from a sample of its triangle
  std::vector<Eigen::Vector3f> samples_;
  std::vector<uint32_t> sample_triangle_;
  std::unique_ptr<cloud::NeighborIndex> index_;
};

}  // namespace evaluation
