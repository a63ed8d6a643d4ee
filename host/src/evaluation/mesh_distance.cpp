#include "evaluation/mesh_distance.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace evaluation {

namespace {

double point_segment_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                              const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double s = length2 > 0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + s * ab - p).norm();
}

}  // namespace

double point_triangle_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                               const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, n = ab.cross(ac);
  const double n2 = n.squaredNorm();
  if (n2 > 0) {
    // Barycentric coordinates of p's projection onto the plane: inside, the plane distance wins.
    const Eigen::Vector3d ap = p - a;
    const double v = ap.cross(ac).dot(n) / n2;
    const double w = ab.cross(ap).dot(n) / n2;
    if (v >= 0 && w >= 0 && v + w <= 1) return std::abs(ap.dot(n)) / std::sqrt(n2);
  }
  // Outside (or degenerate): the nearest point lies on an edge.
  return std::min({point_segment_distance(p, a, b), point_segment_distance(p, b, c),
                   point_segment_distance(p, c, a)});
}

MeshDistance::MeshDistance(const cloud::TriangleMesh& mesh, double spacing) : mesh_(mesh) {
  if (mesh.triangles.empty()) throw std::invalid_argument("the mesh has no triangles");
  Eigen::AlignedBox3f box;
  for (const Eigen::Vector3f& v : mesh.vertices) box.extend(v);
  spacing_ = spacing > 0 ? spacing : box.diagonal().norm() / 200.0;
  if (!(spacing_ > 0)) throw std::invalid_argument("the mesh has no extent");
  const int vertex_count = static_cast<int>(mesh.vertices.size());
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Eigen::Vector3i& tri = mesh.triangles[t];
    if (tri.minCoeff() < 0 || tri.maxCoeff() >= vertex_count) {
      throw std::invalid_argument("a triangle's vertex index is out of range");
    }
    const Eigen::Vector3f a = mesh.vertices[tri[0]], b = mesh.vertices[tri[1]],
                          c = mesh.vertices[tri[2]];
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    // n x n similar sub-triangles with edges <= spacing: every point of one lies within its
    // longest edge of each of its corners, which are samples.
    const int n = std::max(1, static_cast<int>(std::ceil(longest / spacing_)));
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; i + j <= n; ++j) {
        const float u = static_cast<float>(i) / n, v = static_cast<float>(j) / n;
        samples_.push_back(a + u * (b - a) + v * (c - a));
        sample_triangle_.push_back(static_cast<uint32_t>(t));
      }
    }
  }
  index_ = std::make_unique<cloud::NeighborIndex>(samples_);
}

MeshDistance::~MeshDistance() = default;

double MeshDistance::distance(const Eigen::Vector3f& p) const {
  std::vector<uint32_t> nearest;
  std::vector<float> squared;
  index_->knn(p, 1, nearest, squared);
  // The nearest surface point's triangle has a sample within (true distance + spacing) of p, and
  // the true distance is at most the nearest sample's.
  const double bound = std::sqrt(static_cast<double>(squared[0])) + spacing_;
  std::vector<uint32_t> candidates;
  index_->radius(p, static_cast<float>(bound * (1 + 1e-6) + 1e-6), candidates);
  std::vector<uint32_t> triangles;
  triangles.reserve(candidates.size());
  for (uint32_t s : candidates) triangles.push_back(sample_triangle_[s]);
  triangles.push_back(sample_triangle_[nearest[0]]);
  std::sort(triangles.begin(), triangles.end());
  triangles.erase(std::unique(triangles.begin(), triangles.end()), triangles.end());
  double best = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d q = p.cast<double>();
  for (uint32_t t : triangles) {
    const Eigen::Vector3i& tri = mesh_.triangles[t];
    best = std::min(best, point_triangle_distance(q, mesh_.vertices[tri[0]].cast<double>(),
                                                  mesh_.vertices[tri[1]].cast<double>(),
                                                  mesh_.vertices[tri[2]].cast<double>()));
  }
  return best;
}

}  // namespace evaluation
