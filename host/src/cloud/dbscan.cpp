#include "cloud/dbscan.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include "cloud/grid.h"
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
  // Everything below works on the grid's sorted points (p, j); grid.original maps them back.
  const CellGrid grid(points, eps);
  const size_t n = points.size();
  const float r2 = eps * eps;
  auto over_cells = [&](auto&& body) {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, grid.cells()),
                      [&](const tbb::blocked_range<size_t>& r) {
                        for (size_t c = r.begin(); c != r.end(); ++c) {
                          const CellGrid::Block block = grid.block(c);
                          for (uint32_t p = grid.cell_begin(c); p != grid.cell_begin(c + 1); ++p) {
                            body(block, p);
                          }
                        }
                      });
  };

  // Core points: enough points (weight) within eps; the count stops once it is reached.
  std::vector<uint8_t> core(n, 0);
  over_cells([&](const CellGrid::Block& block, uint32_t p) {
    size_t sum = 0;
    grid.for_each_near(block, grid.point(p), r2, [&](uint32_t j, float) {
      sum += weighted ? weights[grid.original(j)] : 1;
      return sum < min_points;
    });
    core[p] = sum >= min_points;
  });

  // Clusters: connected core points; border points: the cluster of the nearest core point (ties:
  // the lowest input index, as in the brute-force reference).
  ConcurrentUnionFind sets(n);
  constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();
  std::vector<uint32_t> nearest_core(n, kNone);
  over_cells([&](const CellGrid::Block& block, uint32_t p) {
    if (core[p]) {
      uint32_t root = sets.find(p);
      grid.for_each_near(block, grid.point(p), r2, [&](uint32_t j, float) {
        if (core[j] && j < p && sets.find(j) != root) {
          sets.unite(p, j);
          root = sets.find(p);
        }
        return true;
      });
      return;
    }
    float best = std::numeric_limits<float>::max();
    uint32_t best_j = kNone;
    grid.for_each_near(block, grid.point(p), r2, [&](uint32_t j, float d2) {
      if (core[j] && (d2 < best || (d2 == best && grid.original(j) < grid.original(best_j)))) {
        best = d2;
        best_j = j;
      }
      return true;
    });
    nearest_core[p] = best_j;
  });
  for (uint32_t p = 0; p < n; ++p) {
    if (core[p]) result.labels[grid.original(p)] = static_cast<int32_t>(sets.find(p));
  }
  for (uint32_t p = 0; p < n; ++p) {
    if (!core[p] && nearest_core[p] != kNone) {
      result.labels[grid.original(p)] = result.labels[grid.original(nearest_core[p])];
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
  if (points.size() <= options.max_points)
    return dbscan_weighted(points, {}, eps, options.min_points);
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
