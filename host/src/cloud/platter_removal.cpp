#include "cloud/platter_removal.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <vector>

#include <Eigen/Eigenvalues>

namespace cloud {

namespace {

double quantile(std::vector<float> values, double q) {
  const size_t k = static_cast<size_t>(q * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

// How far the points with heights in [from, to] reach across the axis: the 90th percentile of
// their distance from their own centre, measured in the plane across the axis.
double spread_across(const PointCloud& cloud, const std::vector<float>& heights,
                     const Eigen::Vector3f& axis, double from, double to) {
  std::vector<Eigen::Vector3f> across;
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  for (size_t i = 0; i < cloud.size(); ++i) {
    if (heights[i] < from || heights[i] > to) continue;
    across.push_back(cloud.points[i] - heights[i] * axis);
    centre += across.back();
  }
  if (across.empty()) return 0;
  centre /= static_cast<float>(across.size());
  std::vector<float> distances;
  for (const Eigen::Vector3f& q : across) distances.push_back((q - centre).norm());
  return quantile(distances, 0.9);
}

}  // namespace

PointCloud remove_platter(const PointCloud& cloud, const Eigen::Vector3f& up,
                          const PlatterOptions& options, CleanStep* step) {
  const auto start = std::chrono::steady_clock::now();
  if (!(up.norm() > 0)) throw std::invalid_argument("platter: the up direction is zero");
  const Eigen::Vector3f axis = up.normalized();
  std::vector<float> heights(cloud.size());
  for (size_t i = 0; i < cloud.size(); ++i) heights[i] = axis.dot(cloud.points[i]);

  std::vector<uint8_t> keep(cloud.size(), 1);
  std::string detail = "no plane across the axis";
  if (cloud.size() >= 100) {
    const double low = quantile(heights, 0.02), high = quantile(heights, 0.98);
    const double bin = options.bin_ratio * (high - low);
    if (bin > 0) {
      const size_t bins = static_cast<size_t>(std::ceil((high - low) / bin)) + 1;
      std::vector<size_t> counts(bins, 0);
      for (float h : heights) {
        if (h >= low && h <= high) ++counts[static_cast<size_t>((h - low) / bin)];
      }
      const size_t peak =
          static_cast<size_t>(std::max_element(counts.begin(), counts.end()) - counts.begin());
      std::vector<size_t> occupied;
      for (size_t c : counts) {
        if (c > 0) occupied.push_back(c);
      }
      std::nth_element(occupied.begin(), occupied.begin() + occupied.size() / 2, occupied.end());
      const double median = static_cast<double>(occupied[occupied.size() / 2]);
      const double share = static_cast<double>(counts[peak]) / static_cast<double>(cloud.size());
      if (share >= options.min_share && counts[peak] >= options.min_contrast * median) {
        // The plane's centre and spread from the points within three bins of the peak.
        const double centre_guess = low + (static_cast<double>(peak) + 0.5) * bin;
        double sum = 0, sum2 = 0;
        size_t n = 0;
        for (float h : heights) {
          if (std::abs(h - centre_guess) <= 3 * bin) sum += h, sum2 += double(h) * h, ++n;
        }
        const double centre = sum / static_cast<double>(n);
        const double spread =
            std::sqrt(std::max(0.0, sum2 / static_cast<double>(n) - centre * centre));
        const double cut = centre + options.margin_sigmas * spread;
        const double plane_width =
            spread_across(cloud, heights, axis, centre - 3 * bin, centre + 3 * bin);
        const double above = static_cast<double>(
            std::count_if(heights.begin(), heights.end(), [cut](float h) { return h > cut; }));
        const double object_width =
            spread_across(cloud, heights, axis, cut, std::numeric_limits<double>::infinity());
        char text[128];
        if (above < options.min_share * static_cast<double>(cloud.size())) {
          // The top of the cloud (a box's lid), not something the object stands on.
          std::snprintf(text, sizeof text, "plane at %.4g with nothing above it: kept", centre);
        } else if (plane_width >= options.min_width_ratio * object_width) {
          for (size_t i = 0; i < cloud.size(); ++i) keep[i] = heights[i] > cut;
          std::snprintf(text, sizeof text,
                        "plane at %.4g holding %.1f %% of the points, cut at %.4g", centre,
                        100 * share, cut);
        } else {
          // A face of the object (a box's top), not a platter reaching beyond the object.
          std::snprintf(text, sizeof text, "plane at %.4g no wider than the object above: kept",
                        centre);
        }
        detail = text;
      }
    }
  }
  PointCloud kept = cloud.select(keep);
  if (step) {
    step->name = "platter";
    step->before = cloud.size();
    step->after = kept.size();
    step->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    step->detail = detail;
  }
  return kept;
}

PointCloud remove_platter_at(const PointCloud& cloud, const PlatterGeometry& g,
                             const PlatterGeometryOptions& options, PlatterCut* cut,
                             CleanStep* step) {
  const auto start = std::chrono::steady_clock::now();
  if (!(g.up.norm() > 0) || !(g.unit_mm > 0) || !(g.radius > 0)) {
    throw std::invalid_argument("platter: the geometry has no axis, scale or radius");
  }
  const Eigen::Vector3f up = g.up.normalized();
  const double unit = g.unit_mm;
  std::vector<float> heights(cloud.size()), radial(cloud.size());
  for (size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f d = cloud.points[i] - g.centre;
    heights[i] = up.dot(d);
    radial[i] = (d - heights[i] * up).norm();
  }

  // The top: the densest bin within the search window, among the points over the platter.
  PlatterCut result;
  result.normal = up;
  result.expected_height = up.dot(g.centre);
  const double window = options.search_mm * unit, bin = options.bin_mm * unit;
  const size_t bins = static_cast<size_t>(std::ceil(2 * window / bin));
  std::vector<size_t> counts(bins, 0);
  for (size_t i = 0; i < cloud.size(); ++i) {
    if (radial[i] > g.radius || std::abs(heights[i]) >= window) continue;
    ++counts[std::min(bins - 1, static_cast<size_t>((heights[i] + window) / bin))];
  }
  // The top as a plane: fitted to the points in the peak's band (a tilted top crosses the band
  // as a strip, which still gives its slope), its normal free within max_tilt_deg of the axis,
  // then refitted to the points within three spreads of that plane.
  Eigen::Vector3f normal = up;
  Eigen::Vector3f origin = g.centre;
  double spread = 0;
  const size_t peak =
      static_cast<size_t>(std::max_element(counts.begin(), counts.end()) - counts.begin());
  std::vector<size_t> sorted = counts;
  std::nth_element(sorted.begin(), sorted.begin() + bins / 2, sorted.end());
  const double median = std::max<double>(1, static_cast<double>(sorted[bins / 2]));
  if (counts[peak] >= options.min_contrast * median && counts[peak] >= 10) {
    const double guess = -window + (static_cast<double>(peak) + 0.5) * bin;
    double reach = 2 * bin;  // the first pass: the peak's band (a tilted top crosses it too)
    for (int pass = 0; pass < 2; ++pass) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      std::vector<Eigen::Vector3d> near;
      for (size_t i = 0; i < cloud.size(); ++i) {
        if (radial[i] > g.radius) continue;
        const double d = pass == 0 ? heights[i] - guess : normal.dot(cloud.points[i] - origin);
        if (std::abs(d) > reach) continue;
        near.push_back(cloud.points[i].cast<double>());
        sum += near.back();
      }
      if (near.size() < 10) break;
      const Eigen::Vector3d mean = sum / static_cast<double>(near.size());
      Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
      for (const Eigen::Vector3d& p : near) scatter += (p - mean) * (p - mean).transpose();
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
      Eigen::Vector3f fitted = eigen.eigenvectors().col(0).cast<float>();
      if (fitted.dot(up) < 0) fitted = -fitted;
      if (std::acos(std::min(1.0f, fitted.dot(up))) > options.max_tilt_deg * M_PI / 180) break;
      normal = fitted;
      origin = mean.cast<float>();
      spread = std::sqrt(std::max(0.0, eigen.eigenvalues()(0) / static_cast<double>(near.size())));
      reach = std::max(2 * bin, 3 * spread);
      result.refined = true;
    }
  }
  if (!result.refined) {  // no top where the machine puts it: the geometry is not this cloud's
    if (step) {
      char text[160];
      std::snprintf(text, sizeof text,
                    "no plane within %.0f mm of where the turntable puts the platter's top (%.4g)",
                    options.search_mm, result.expected_height);
      *step = {"platter", cloud.size(), cloud.size(), 0, text};
    }
    if (cut) *cut = result;
    return cloud;
  }
  const double margin = std::max(options.margin_sigmas * spread, options.min_margin_mm * unit);
  const double outside_radius = g.radius + options.rim_margin_mm * unit;
  std::vector<uint8_t> keep(cloud.size(), 1);
  for (size_t i = 0; i < cloud.size(); ++i) {
    if (normal.dot(cloud.points[i] - origin) <= margin) {
      keep[i] = 0, ++result.below;
    } else if (radial[i] > outside_radius) {
      keep[i] = 0, ++result.outside;
    }
  }
  const double top = up.dot(origin - g.centre);
  const double cut_above = top + margin;
  result.normal = normal;
  result.height = result.expected_height + top;
  result.cut = result.expected_height + cut_above;
  PointCloud kept = cloud.select(keep);
  if (step) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "platter from the turntable: top at %.4g (expected %.4g, %+.1f mm), cut at "
                  "%.4g; %zu on or below it, %zu beyond the platter's radius",
                  result.height, result.expected_height, top / unit, result.cut, result.below,
                  result.outside);
    step->name = "platter";
    step->before = cloud.size();
    step->after = kept.size();
    step->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    step->detail = text;
  }
  if (cut) *cut = result;
  return kept;
}

}  // namespace cloud
