// Exact neighbour search over a cloud's points with nanoflann's k-d tree (the fastest exact
// 3-D search among the project's libraries), shared by DBSCAN, the outlier filters and ε's
// automatic choice.
#pragma once

#include <Eigen/Core>
#include <nanoflann.hpp>

#include <cstdint>
#include <memory>
#include <vector>

namespace cloud {

class NeighborIndex {
 public:
  // Indexes `points`, which must outlive the index. Throws std::invalid_argument for a point that
  // is not finite.
  explicit NeighborIndex(const std::vector<Eigen::Vector3f>& points);
  ~NeighborIndex();

  // Indices of the points within `radius` of `query` (the point itself included), unsorted.
  void radius(const Eigen::Vector3f& query, float radius, std::vector<uint32_t>& out) const;
  // How many points lie within `radius`, counting stops at `limit`.
  size_t count_within(const Eigen::Vector3f& query, float radius, size_t limit) const;
  // The `k` nearest points' squared distances, nearest first (the point itself included).
  void knn(const Eigen::Vector3f& query, size_t k, std::vector<uint32_t>& indices,
           std::vector<float>& squared_distances) const;

 private:
  struct Adaptor {
    const std::vector<Eigen::Vector3f>* points;
    size_t kdtree_get_point_count() const { return points->size(); }
    float kdtree_get_pt(size_t i, size_t dim) const { return (*points)[i][dim]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Adaptor>,
                                                   Adaptor, 3, uint32_t>;
  Adaptor adaptor_;
  std::unique_ptr<Tree> tree_;
};

}  // namespace cloud
