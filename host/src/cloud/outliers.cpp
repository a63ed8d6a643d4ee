#include "cloud/outliers.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "cloud/grid.h"
#include "cloud/neighbors.h"

namespace cloud {

namespace {

// The distance to the k-th neighbour that a `share` of the points are within, estimated on every
// s-th point: there the (k + 1) / s-th neighbour lies about as far, whatever the cloud's dimension.
float k_distance_quantile(const std::vector<Eigen::Vector3f>& points, size_t k, double share) {
  const size_t s = std::max<size_t>(1, (k + 1) / 3);
  std::vector<Eigen::Vector3f> sub;
  for (size_t i = 0; i < points.size(); i += s) sub.push_back(points[i]);
  const size_t sub_k = std::min(sub.size(), std::max<size_t>(2, (k + 1 + s / 2) / s + 1));
  const NeighborIndex index(sub);
  const size_t step = std::max<size_t>(1, sub.size() / 4096);
  std::vector<float> sample;
  std::vector<uint32_t> idx;
  std::vector<float> d2;
  for (size_t i = 0; i < sub.size(); i += step) {
    index.knn(sub[i], sub_k, idx, d2);
    sample.push_back(std::sqrt(d2.back()));
  }
  const auto at = sample.begin() + ptrdiff_t(share * double(sample.size() - 1));
  std::nth_element(sample.begin(), at, sample.end());
  return *at;
}

// Sets mean[i] for the points not yet `done` whose k + 1 nearest (themselves included) lie in
// their block of `grid` nearer than the block's nearest face: then no point outside is nearer.
void knn_on_grid(const CellGrid& grid, size_t k, std::vector<uint8_t>& done,
                 std::vector<double>& mean) {
  tbb::enumerable_thread_specific<std::vector<float>> buffers;
  tbb::parallel_for(tbb::blocked_range<size_t>(0, grid.cells()),
                    [&](const tbb::blocked_range<size_t>& r) {
                      std::vector<float>& near = buffers.local();
                      for (size_t c = r.begin(); c != r.end(); ++c) {
                        std::optional<CellGrid::Block> block;
                        for (uint32_t p = grid.cell_begin(c); p != grid.cell_begin(c + 1); ++p) {
                          const uint32_t i = grid.original(p);
                          if (done[i]) continue;
                          if (!block) block = grid.block(c);
                          const Eigen::Vector3f q = grid.point(p);
                          const float margin = grid.block_margin(c, q);
                          near.clear();
                          grid.squared_distances_within(*block, q, margin * margin, near);
                          if (near.size() <= k) continue;
                          std::nth_element(near.begin(), near.begin() + ptrdiff_t(k), near.end());
                          // Nearest first, as a k-d tree hands them: the sums match PCL's to the
                          // last bit.
                          std::sort(near.begin(), near.begin() + ptrdiff_t(k + 1));
                          double sum = 0;
                          for (size_t j = 1; j <= k; ++j) sum += std::sqrt(double(near[j]));
                          mean[i] = sum / double(k);
                          done[i] = 1;
                        }
                      }
                    });
}

// Each point's mean distance to its k nearest neighbours (itself not counted). Most queries are
// answered on a grid whose cell suits the denser 40 % of the cloud (there a radius query costs far
// less than a k-d tree's walk; measured best among 30-70 % and two-grid mixes); the rest, sparse
// points, ask a k-d tree built on the grid-sorted points, so that its leaves are close in memory.
std::vector<double> mean_knn_distances(const std::vector<Eigen::Vector3f>& points, size_t k) {
  Eigen::Vector3f low = points[0], high = points[0];
  for (const Eigen::Vector3f& p : points) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  std::vector<double> mean(points.size());
  std::vector<uint8_t> done(points.size(), 0);
  // Positive, and at most 2^20 cells across.
  const CellGrid grid(points, std::max({k_distance_quantile(points, k, 0.4),
                                        (high - low).maxCoeff() / float(1 << 20), 1e-30f}));
  knn_on_grid(grid, k, done, mean);
  std::vector<Eigen::Vector3f> sorted(points.size());
  for (uint32_t p = 0; p < sorted.size(); ++p) sorted[p] = grid.point(p);
  const NeighborIndex index(sorted);
  tbb::parallel_for(tbb::blocked_range<uint32_t>(0, uint32_t(points.size())),
                    [&](const tbb::blocked_range<uint32_t>& r) {
                      std::vector<uint32_t> idx;
                      std::vector<float> d2;
                      for (uint32_t p = r.begin(); p != r.end(); ++p) {
                        const uint32_t i = grid.original(p);
                        if (done[i]) continue;
                        index.knn(sorted[p], k + 1, idx, d2);
                        double sum = 0;
                        for (size_t j = 1; j <= k; ++j) sum += std::sqrt(double(d2[j]));
                        mean[i] = sum / double(k);
                      }
                    });
  return mean;
}

}  // namespace

std::vector<uint8_t> statistical_outliers(const std::vector<Eigen::Vector3f>& points, size_t k,
                                          double std_ratio, SorStats* stats) {
  if (k == 0) throw std::invalid_argument("statistical outlier removal: k must be at least 1");
  if (points.size() <= k) {
    throw std::invalid_argument("statistical outlier removal: " + std::to_string(points.size()) +
                                " points, more than k = " + std::to_string(k) + " needed");
  }
  const std::vector<double> mean_dist = mean_knn_distances(points, k);
  // PCL's estimate: sample variance (n - 1) over all points.
  double sum = 0, sq_sum = 0;
  for (double d : mean_dist) {
    sum += d;
    sq_sum += d * d;
  }
  const double n = double(points.size());
  SorStats s;
  s.mean = sum / n;
  s.stddev = std::sqrt(std::max(0.0, (sq_sum - sum * sum / n) / (n - 1)));
  s.threshold = s.mean + std_ratio * s.stddev;
  if (stats) *stats = s;
  std::vector<uint8_t> keep(points.size());
  for (size_t i = 0; i < points.size(); ++i) keep[i] = mean_dist[i] <= s.threshold;
  return keep;
}

std::vector<uint8_t> radius_outliers(const std::vector<Eigen::Vector3f>& points, float radius,
                                     size_t min_neighbors) {
  if (!(radius > 0)) throw std::invalid_argument("radius outlier removal: radius must be positive");
  std::vector<uint8_t> keep(points.size(), 0);
  if (points.empty()) return keep;
  const CellGrid grid(points, radius);
  tbb::parallel_for(size_t(0), grid.cells(), [&](size_t c) {
    const CellGrid::Block block = grid.block(c);
    for (uint32_t p = grid.cell_begin(c); p != grid.cell_begin(c + 1); ++p) {
      size_t count = 0;  // the point itself included
      grid.for_each_near(block, grid.point(p), radius * radius,
                         [&](uint32_t, float) { return ++count < min_neighbors + 1; });
      keep[grid.original(p)] = count >= min_neighbors + 1;
    }
  });
  return keep;
}

}  // namespace cloud
