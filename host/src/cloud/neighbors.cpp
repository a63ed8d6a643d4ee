#include "cloud/neighbors.h"

#include <stdexcept>

namespace cloud {
namespace {

// Collects indices only; nanoflann's own radius set also stores distances.
struct IndexCollector {
  float radius_sq;
  std::vector<uint32_t>* out;
  size_t size() const { return out->size(); }
  bool full() const { return true; }
  float worstDist() const { return radius_sq; }
  bool addPoint(float dist, uint32_t index) {
    if (dist < radius_sq) out->push_back(index);
    return true;
  }
};

// Counts, and stops the search once `limit` points are found.
struct Counter {
  float radius_sq;
  size_t limit;
  size_t count = 0;
  size_t size() const { return count; }
  bool full() const { return true; }
  float worstDist() const { return radius_sq; }
  bool addPoint(float dist, uint32_t) {
    if (dist < radius_sq) ++count;
    return count < limit;
  }
};

}  // namespace

NeighborIndex::NeighborIndex(const std::vector<Eigen::Vector3f>& points) : adaptor_{&points} {
  for (const Eigen::Vector3f& p : points) {
    if (!p.allFinite()) throw std::invalid_argument("neighbour search: a point is not finite");
  }
  tree_ = std::make_unique<Tree>(3, adaptor_, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  tree_->buildIndex();
}

NeighborIndex::~NeighborIndex() = default;

void NeighborIndex::radius(const Eigen::Vector3f& query, float radius,
                           std::vector<uint32_t>& out) const {
  out.clear();
  IndexCollector collector{radius * radius, &out};
  tree_->findNeighbors(collector, query.data(), nanoflann::SearchParams(32, 0, false));
}

size_t NeighborIndex::count_within(const Eigen::Vector3f& query, float radius, size_t limit) const {
  if (limit == 0) return 0;
  Counter counter{radius * radius, limit};
  tree_->findNeighbors(counter, query.data(), nanoflann::SearchParams(32, 0, false));
  return counter.count;
}

void NeighborIndex::knn(const Eigen::Vector3f& query, size_t k, std::vector<uint32_t>& indices,
                        std::vector<float>& squared_distances) const {
  k = std::min(k, adaptor_.points->size());
  indices.resize(k);
  squared_distances.resize(k);
  const size_t found = tree_->knnSearch(query.data(), k, indices.data(), squared_distances.data());
  indices.resize(found);
  squared_distances.resize(found);
}

}  // namespace cloud
