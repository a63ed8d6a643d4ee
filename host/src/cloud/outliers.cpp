#include "cloud/outliers.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "cloud/grid.h"
#include "cloud/neighbors.h"

namespace cloud {

namespace {

// Each point's mean distance to its k nearest neighbours (itself not counted). Most queries are
// answered on a grid whose cell is the k-distance of the densest 40 % of a sample: the candidates
// in the point's 3x3x3 block nearer than the block's nearest face are exact when there are k + 1
// of them. The rest (sparse points) ask the k-d tree.
std::vector<double> mean_knn_distances(const std::vector<Eigen::Vector3f>& points, size_t k) {
  const NeighborIndex index(points);
  const size_t step = std::max<size_t>(1, points.size() / 4096);
  std::vector<float> sample;
  std::vector<uint32_t> idx;
  std::vector<float> d2;
  for (size_t i = 0; i < points.size(); i += step) {
    index.knn(points[i], k + 1, idx, d2);
    sample.push_back(std::sqrt(d2.back()));
  }
  const auto at = sample.begin() + ptrdiff_t(sample.size() * 4 / 10);
  std::nth_element(sample.begin(), at, sample.end());
  Eigen::Vector3f low = points[0], high = points[0];
  for (const Eigen::Vector3f& p : points) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  // Positive, and at most 2^20 cells across.
  const float cell = std::max({*at, (high - low).maxCoeff() / float(1 << 20), 1e-30f});
  const CellGrid grid(points, cell);

  std::vector<double> mean(points.size());
  tbb::enumerable_thread_specific<std::vector<float>> buffers;
  tbb::parallel_for(tbb::blocked_range<size_t>(0, grid.cells()),
                    [&](const tbb::blocked_range<size_t>& r) {
                      std::vector<float>& near = buffers.local();
                      std::vector<uint32_t> tree_idx;
                      std::vector<float> tree_d2;
                      for (size_t c = r.begin(); c != r.end(); ++c) {
                        const CellGrid::Block block = grid.block(c);
                        for (uint32_t p = grid.cell_begin(c); p != grid.cell_begin(c + 1); ++p) {
                          const Eigen::Vector3f q = grid.point(p);
                          const float margin = grid.block_margin(c, q);
                          near.clear();
                          grid.for_each_near(block, q, margin * margin, [&](uint32_t, float d) {
                            near.push_back(d);
                            return true;
                          });
                          const float* nearest = near.data();
                          if (near.size() > k) {
                            std::nth_element(near.begin(), near.begin() + ptrdiff_t(k), near.end());
                            std::sort(near.begin(), near.begin() + ptrdiff_t(k + 1));
                          } else {
                            index.knn(q, k + 1, tree_idx, tree_d2);
                            nearest = tree_d2.data();
                          }
                          // Nearest first, as a k-d tree hands them: the sums match PCL's to the
                          // last bit.
                          double sum = 0;
                          for (size_t j = 1; j <= k; ++j) sum += std::sqrt(double(nearest[j]));
                          mean[grid.original(p)] = sum / double(k);
                        }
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
