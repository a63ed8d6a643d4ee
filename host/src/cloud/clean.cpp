#include "cloud/clean.h"

#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "cloud/outliers.h"

namespace cloud {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Applies `keep`, records the step and refuses to hand back an empty cloud.
PointCloud apply(const PointCloud& cloud, const std::vector<uint8_t>& keep, CleanStep step,
                 std::chrono::steady_clock::time_point start, CleanReport& report) {
  PointCloud out = cloud.select(keep);
  step.before = cloud.size();
  step.after = out.size();
  step.seconds = seconds_since(start);
  report.steps.push_back(step);
  if (out.empty()) {
    throw std::runtime_error(step.name + " removed every point of the cloud (" + step.detail +
                             "): relax its options");
  }
  return out;
}

}  // namespace

PointCloud clean(const PointCloud& cloud, const CleanOptions& options, CleanReport* report_out) {
  CleanReport local;
  CleanReport& report = report_out ? *report_out : local;
  if (cloud.empty()) throw std::runtime_error("the dense cloud is empty: nothing to clean");
  PointCloud current = cloud;
  try {
    if (options.dbscan) {
      const auto start = std::chrono::steady_clock::now();
      const DbscanResult result = dbscan(current.points, options.dbscan_options);
      report.eps = result.eps;
      char detail[160];
      std::snprintf(detail, sizeof detail, "eps %.4g%s, MinPts %zu, %zu clusters%s", result.eps,
                    options.dbscan_options.eps > 0 ? "" : " (auto)",
                    options.dbscan_options.min_points, result.clusters,
                    result.downsampled ? ", on voxels" : "");
      current = apply(current, largest_cluster(result), {"dbscan", 0, 0, 0, detail}, start, report);
    }
    if (options.sor) {
      const auto start = std::chrono::steady_clock::now();
      const auto keep = statistical_outliers(current.points, options.sor_k, options.sor_std_ratio);
      char detail[80];
      std::snprintf(detail, sizeof detail, "k %zu, %.2g sigma", options.sor_k,
                    options.sor_std_ratio);
      current = apply(current, keep, {"sor", 0, 0, 0, detail}, start, report);
    }
    if (options.radius > 0) {
      const auto start = std::chrono::steady_clock::now();
      const auto keep =
          radius_outliers(current.points, options.radius, options.radius_min_neighbors);
      char detail[80];
      std::snprintf(detail, sizeof detail, "radius %.4g, %zu neighbours", options.radius,
                    options.radius_min_neighbors);
      current = apply(current, keep, {"radius", 0, 0, 0, detail}, start, report);
    }
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("the dense cloud cannot be cleaned: ") + e.what());
  }
  return current;
}

}  // namespace cloud
