#include "cloud/outliers.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "cloud/neighbors.h"

namespace cloud {

std::vector<uint8_t> statistical_outliers(const std::vector<Eigen::Vector3f>& points, size_t k,
                                          double std_ratio, SorStats* stats) {
  if (k == 0) throw std::invalid_argument("statistical outlier removal: k must be at least 1");
  if (points.size() <= k) {
    throw std::invalid_argument("statistical outlier removal: " + std::to_string(points.size()) +
                                " points, more than k = " + std::to_string(k) + " needed");
  }
  const NeighborIndex index(points);
  std::vector<double> mean_dist(points.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, points.size()),
                    [&](const tbb::blocked_range<size_t>& r) {
                      std::vector<uint32_t> idx;
                      std::vector<float> d2;
                      for (size_t i = r.begin(); i != r.end(); ++i) {
                        index.knn(points[i], k + 1, idx, d2);
                        double sum = 0;
                        for (size_t j = 1; j < d2.size(); ++j) sum += std::sqrt(double(d2[j]));
                        mean_dist[i] = sum / double(k);
                      }
                    });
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
  const NeighborIndex index(points);
  tbb::parallel_for(size_t(0), points.size(), [&](size_t i) {
    keep[i] = index.count_within(points[i], radius, min_neighbors + 1) >= min_neighbors + 1;
  });
  return keep;
}

}  // namespace cloud
