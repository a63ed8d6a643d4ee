// Outlier filters after clustering: statistical outlier removal with PCL's definition (so PCL's
// StatisticalOutlierRemoval is the reference the tests and bench-dense compare with), and radius
// outlier removal. Both return one keep flag per point; multi-threaded with TBB.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace cloud {

struct SorStats {
  double mean = 0;  // of the points' mean distances to their k neighbours
  double stddev = 0;
  double threshold = 0;  // mean + std_ratio * stddev: points farther on average are dropped
};

// Keeps a point when its mean distance to its k nearest neighbours (itself not counted) is at most
// mean + std_ratio * stddev over the cloud. Throws std::invalid_argument for k 0 or a cloud of at
// most k points.
std::vector<uint8_t> statistical_outliers(const std::vector<Eigen::Vector3f>& points, size_t k,
                                          double std_ratio, SorStats* stats = nullptr);

// Keeps a point with at least `min_neighbors` other points within `radius`. Throws
// std::invalid_argument for a radius that is not positive.
std::vector<uint8_t> radius_outliers(const std::vector<Eigen::Vector3f>& points, float radius,
                                     size_t min_neighbors);

}  // namespace cloud
