// The cleanup chain the scanner's design prescribes for the fused cloud: DBSCAN keeping the
// largest cluster (the object), statistical outlier removal, then optional radius outlier removal.
#pragma once

#include <string>
#include <vector>

#include "cloud/dbscan.h"
#include "cloud/point_cloud.h"

namespace cloud {

struct CleanOptions {
  bool dbscan = true;
  DbscanOptions dbscan_options;
  bool sor = true;
  size_t sor_k = 20;
  double sor_std_ratio = 2.0;
  float radius = 0;  // radius outlier removal; 0: off
  size_t radius_min_neighbors = 5;
};

struct CleanStep {
  std::string name;  // "dbscan", "sor", "radius"
  size_t before = 0, after = 0;
  double seconds = 0;
  std::string detail;  // e.g. "eps 0.0021 (auto), 3 clusters"
};

struct CleanReport {
  std::vector<CleanStep> steps;
  float eps = 0;
};

// The cleaned cloud. Throws std::runtime_error with a message for the user when the cloud is
// empty or degenerate, or when a step would remove every point.
PointCloud clean(const PointCloud& cloud, const CleanOptions& options, CleanReport* report);

}  // namespace cloud
