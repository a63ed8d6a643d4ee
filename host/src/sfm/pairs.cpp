#include "sfm/pairs.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

namespace sfm {
using colmap::VerifiedPair;

std::vector<double> evenly_spaced_angles(size_t count) {
  std::vector<double> angles(count);
  for (size_t i = 0; i < count; ++i) angles[i] = 360.0 * static_cast<double>(i) / count;
  return angles;
}

double angle_between_deg(double a_deg, double b_deg) {
  const double d = std::fabs(std::remainder(a_deg - b_deg, 360.0));
  return std::min(d, 180.0);
}

double widest_gap_deg(const std::vector<double>& angles_deg) {
  std::vector<double> around;
  for (double a : angles_deg) around.push_back(a - 360.0 * std::floor(a / 360.0));
  std::sort(around.begin(), around.end());
  if (around.empty()) return 360;
  double widest = around.front() + 360 - around.back();  // across 0°
  for (size_t i = 1; i < around.size(); ++i) widest = std::max(widest, around[i] - around[i - 1]);
  return widest;
}

std::vector<IndexPair> turntable_pairs(const std::vector<double>& angles_deg, size_t neighbours) {
  const size_t n = angles_deg.size();
  std::vector<size_t> ring(n);
  std::iota(ring.begin(), ring.end(), 0);
  auto wrapped = [](double a) { return a - 360.0 * std::floor(a / 360.0); };
  std::stable_sort(ring.begin(), ring.end(), [&](size_t a, size_t b) {
    return wrapped(angles_deg[a]) < wrapped(angles_deg[b]);
  });
  std::set<IndexPair> pairs;
  const size_t reach = std::min(neighbours, n / 2);
  for (size_t position = 0; position < n; ++position) {
    for (size_t step = 1; step <= reach; ++step) {
      const size_t a = ring[position], b = ring[(position + step) % n];
      if (a != b) pairs.insert({std::min(a, b), std::max(a, b)});
    }
  }
  return {pairs.begin(), pairs.end()};
}

std::optional<IndexPair> choose_initial_pair(const std::vector<double>& angles_deg,
                                             const std::map<IndexPair, VerifiedPair>& verified,
                                             double min_deg, double max_deg) {
  std::optional<IndexPair> best;
  int best_inliers = 0;
  for (const auto& [pair, geometry] : verified) {
    if (geometry.degenerate() || geometry.inliers <= best_inliers) continue;
    const double apart = angle_between_deg(angles_deg.at(pair.first), angles_deg.at(pair.second));
    if (apart < min_deg || apart > max_deg) continue;
    best = pair;
    best_inliers = geometry.inliers;
  }
  return best;
}

}  // namespace sfm
