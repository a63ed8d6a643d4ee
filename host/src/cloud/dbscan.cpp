#include "cloud/dbscan.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include "cloud/neighbors.h"
#include "cloud/voxel.h"

namespace cloud {
namespace {

// Lock-free union-find: roots link to the smaller index, so concurrent unions agree.
class ConcurrentUnionFind {
 public:
  explicit ConcurrentUnionFind(size_t n) : parent_(n) {
    for (size_t i = 0; i < n; ++i) parent_[i].store(static_cast<uint32_t>(i));
  }
  uint32_t find(uint32_t x) {
    while (true) {
      uint32_t p = parent_[x].load(std::memory_order_relaxed);
      if (p == x) return x;
      const uint32_t gp = parent_[p].load(std::memory_order_relaxed);
      if (gp != p) parent_[x].compare_exchange_weak(p, gp, std::memory_order_relaxed);  // halving
      x = gp;
    }
  }
  void unite(uint32_t a, uint32_t b) {
    while (true) {
      a = find(a);
      b = find(b);
      if (a == b) return;
      if (a < b) std::swap(a, b);
      uint32_t expected = a;
      if (parent_[a].compare_exchange_strong(expected, b)) return;
    }
  }

 private:
  std::vector<std::atomic<uint32_t>> parent_;
};

// Numbers the clusters by size, largest first, ties by their lowest point index.
size_t canonical_labels(std::vector<int32_t>& labels) {
  std::vector<size_t> size, first;
  for (size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] < 0) continue;
    const size_t l = static_cast<size_t>(labels[i]);
    if (l >= size.size()) {
      size.resize(l + 1, 0);
      first.resize(l + 1, std::numeric_limits<size_t>::max());
    }
    ++size[l];
    first[l] = std::min(first[l], i);
  }
  std::vector<int32_t> order(size.size());
  std::iota(order.begin(), order.end(), 0);
  order.erase(std::remove_if(order.begin(), order.end(), [&](int32_t l) { return size[l] == 0; }),
              order.end());
  std::sort(order.begin(), order.end(), [&](int32_t a, int32_t b) {
    return size[a] != size[b] ? size[a] > size[b] : first[a] < first[b];
  });
  std::vector<int32_t> rank(size.size(), -1);
  for (size_t r = 0; r < order.size(); ++r) rank[order[r]] = static_cast<int32_t>(r);
  for (int32_t& l : labels) {
    if (l >= 0) l = rank[l];
  }
  return order.size();
}

void check_min_points(size_t min_points) {
  if (min_points == 0) throw std::invalid_argument("DBSCAN: MinPts must be at least 1");
}

}  // namespace

DbscanResult dbscan_weighted(const std::vector<Eigen::Vector3f>& points,
                             const std::vector<uint32_t>& weights, float eps, size_t min_points) {
  check_min_points(min_points);
  if (!(eps > 0)) throw std::invalid_argument("DBSCAN: eps must be positive");
  const bool weighted = !weights.empty();
  if (weighted && weights.size() != points.size()) {
    throw std::invalid_argument("DBSCAN: one weight per point needed");
  }
  DbscanResult result;
  result.eps = eps;
  result.clustered_points = points.size();
  result.labels.assign(points.size(), -1);
  if (points.empty()) return result;
  const NeighborIndex index(points);
  const size_t n = points.size();
  std::vector<uint8_t> core(n, 0);
  tbb::enumerable_thread_specific<std::vector<uint32_t>> scratch;

  // Core points: enough points (weight) within eps.
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n), [&](const tbb::blocked_range<size_t>& r) {
    std::vector<uint32_t>& near = scratch.local();
    for (size_t i = r.begin(); i != r.end(); ++i) {
      if (!weighted) {
        core[i] = index.count_within(points[i], eps, min_points) >= min_points;
        continue;
      }
      index.radius(points[i], eps, near);
      size_t sum = 0;
      for (uint32_t j : near) sum += weights[j];
      core[i] = sum >= min_points;
    }
  });

  // Clusters: connected core points; border points: the cluster of the nearest core point.
  ConcurrentUnionFind sets(n);
  std::vector<uint32_t> nearest_core(n, std::numeric_limits<uint32_t>::max());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n), [&](const tbb::blocked_range<size_t>& r) {
    std::vector<uint32_t>& near = scratch.local();
    for (size_t i = r.begin(); i != r.end(); ++i) {
      index.radius(points[i], eps, near);
      const uint32_t self = static_cast<uint32_t>(i);
      if (core[i]) {
        for (uint32_t j : near) {
          if (core[j] && j < self) sets.unite(self, j);
        }
        continue;
      }
      float best = std::numeric_limits<float>::max();
      for (uint32_t j : near) {
        if (!core[j]) continue;
        const float d = (points[j] - points[i]).squaredNorm();
        if (d < best || (d == best && j < nearest_core[i])) {
          best = d;
          nearest_core[i] = j;
        }
      }
    }
  });
  for (size_t i = 0; i < n; ++i) {
    if (core[i]) {
      result.labels[i] = static_cast<int32_t>(sets.find(static_cast<uint32_t>(i)));
    }
  }
  for (size_t i = 0; i < n; ++i) {
    if (!core[i] && nearest_core[i] != std::numeric_limits<uint32_t>::max()) {
      result.labels[i] = result.labels[nearest_core[i]];
    }
  }
  result.clusters = canonical_labels(result.labels);
  return result;
}

float auto_eps(const std::vector<Eigen::Vector3f>& points, size_t min_points, size_t sample) {
  check_min_points(min_points);
  if (points.size() < min_points + 1) {
    throw std::invalid_argument("DBSCAN: " + std::to_string(points.size()) +
                                " points are too few to choose eps (MinPts " +
                                std::to_string(min_points) + ")");
  }
  const NeighborIndex index(points);
  const size_t step = std::max<size_t>(1, points.size() / std::max<size_t>(sample, 1));
  const size_t count = (points.size() + step - 1) / step;
  std::vector<float> kdist(count);
  tbb::parallel_for(size_t(0), count, [&](size_t s) {
    std::vector<uint32_t> idx;
    std::vector<float> d2;
    index.knn(points[s * step], min_points + 1, idx, d2);
    kdist[s] = std::sqrt(d2.back());
  });
  std::sort(kdist.begin(), kdist.end());
  const float low = kdist.front(), high = kdist.back();
  if (!(high > 0)) throw std::invalid_argument("DBSCAN: degenerate cloud, all points coincide");
  // Knee: the point of the normalised curve farthest below the chord from its first to last point.
  size_t knee = 0;
  double farthest = -1;
  for (size_t i = 0; i < count; ++i) {
    const double x = count > 1 ? double(i) / double(count - 1) : 0;
    const double y = (kdist[i] - low) / double(high - low);
    if (x - y > farthest) {
      farthest = x - y;
      knee = i;
    }
  }
  return kdist[knee] > 0 ? kdist[knee] : high;
}

DbscanResult dbscan(const std::vector<Eigen::Vector3f>& points, const DbscanOptions& options) {
  check_min_points(options.min_points);
  const float eps = options.eps > 0 ? options.eps : auto_eps(points, options.min_points);
  if (points.size() <= options.max_points) return dbscan_weighted(points, {}, eps, options.min_points);
  const VoxelGrid grid = voxelize(points, eps / 2);
  DbscanResult coarse = dbscan_weighted(grid.centroids, grid.counts, eps, options.min_points);
  DbscanResult result;
  result.eps = eps;
  result.downsampled = true;
  result.clustered_points = grid.centroids.size();
  result.labels.resize(points.size());
  for (size_t i = 0; i < points.size(); ++i) result.labels[i] = coarse.labels[grid.voxel_of[i]];
  result.clusters = canonical_labels(result.labels);
  return result;
}

std::vector<uint8_t> largest_cluster(const DbscanResult& result) {
  std::vector<uint8_t> keep(result.labels.size());
  for (size_t i = 0; i < keep.size(); ++i) keep[i] = result.labels[i] == 0;
  return keep;
}

}  // namespace cloud
