#include "mvs/platter_region.h"

#include <algorithm>
#include <cmath>

#include "cloud/dbscan.h"

namespace mvs {
namespace {

float quantile_of(std::vector<float> values, double q) {
  const size_t k = std::min(values.size() - 1, static_cast<size_t>(q * double(values.size())));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

}  // namespace

std::optional<PlatterRegion> platter_region(const std::vector<Eigen::Vector3f>& sparse_points,
                                            const cloud::PlatterGeometry& geometry,
                                            const cloud::PlatterGeometryOptions& top_options,
                                            const PlatterRegionOptions& options, std::string* why) {
  cloud::PointCloud sparse;
  sparse.points = sparse_points;
  cloud::PlatterCut cut;
  const cloud::PointCloud above =
      cloud::remove_platter_at(sparse, geometry, top_options, &cut, nullptr);
  if (!cut.refined) {
    if (why) *why = "no platter top among the sparse points";
    return std::nullopt;
  }
  PlatterRegion region;
  region.up = cut.normal.normalized();
  region.centre = geometry.centre +
                  geometry.up.normalized() * static_cast<float>(cut.height - cut.expected_height);
  const float low = static_cast<float>(options.min_object_height_mm) * geometry.unit_mm;
  std::vector<Eigen::Vector3f> raised;  // not the platter's own points, a little above its top
  for (const Eigen::Vector3f& p : above.points) {
    if (region.up.dot(p - region.centre) >= low) raised.push_back(p);
  }
  // The object is the largest cluster of those: a printed platter leaves strays above it all over.
  std::vector<float> radius, height;
  if (raised.size() > options.min_object_points) {
    cloud::DbscanOptions clusters;
    clusters.min_points = options.cluster_min_points;
    const std::vector<uint8_t> object = cloud::largest_cluster(cloud::dbscan(raised, clusters));
    for (size_t i = 0; i < raised.size(); ++i) {
      if (!object[i]) continue;
      const Eigen::Vector3f d = raised[i] - region.centre;
      height.push_back(region.up.dot(d));
      radius.push_back((d - height.back() * region.up).norm());
    }
  }
  if (radius.size() < options.min_object_points) {
    if (why) *why = "too few sparse points above the platter";
    return std::nullopt;
  }
  const float margin = static_cast<float>(options.object_margin_mm) * geometry.unit_mm;
  const float growth = static_cast<float>(options.object_growth);
  region.platter_radius = geometry.radius;
  region.volume_radius = quantile_of(radius, options.quantile) * growth + margin;
  region.volume_height = quantile_of(height, options.quantile) * growth + margin;
  return region;
}

cv::Mat platter_only_depth(const View& view, const PlatterRegion& region) {
  cv::Mat depth = cv::Mat::zeros(view.height(), view.width(), CV_32F);
  const Eigen::Vector3f origin = view.center() - region.centre;  // the axis frame's origin
  const Eigen::Matrix3f to_world = view.R.transpose() * view.K.inverse();
  const Eigen::Vector3f& up = region.up;
  const float origin_height = up.dot(origin);
  if (!(origin_height > 0)) return depth;  // a camera below the top sees it from beneath
  const Eigen::Vector3f origin_across = origin - origin_height * up;
  const float r2 = region.volume_radius * region.volume_radius;
  for (int y = 0; y < view.height(); ++y) {
    float* row = depth.ptr<float>(y);
    for (int x = 0; x < view.width(); ++x) {
      // s is the depth: the ray's camera-frame z grows by 1 per unit of s.
      const Eigen::Vector3f ray = to_world * Eigen::Vector3f(float(x), float(y), 1);
      const float descent = -up.dot(ray);
      if (!(descent > 0)) continue;  // above the horizon of the top
      const float s_top = origin_height / descent;
      const Eigen::Vector3f ray_across = ray + descent * up;
      const Eigen::Vector3f hit_across = origin_across + s_top * ray_across;
      if (hit_across.squaredNorm() > region.platter_radius * region.platter_radius) continue;
      // Where the ray is within the volume's radius of the axis: |o + s d|^2 <= r^2 across it.
      const float a = ray_across.squaredNorm(), b = origin_across.dot(ray_across);
      const float c = origin_across.squaredNorm() - r2;
      const float disc = b * b - a * c;
      if (disc >= 0 && a > 0) {
        const float s_in = (-b - std::sqrt(disc)) / a, s_out = (-b + std::sqrt(disc)) / a;
        const float s_last = std::min(s_out, s_top);  // its lowest point inside the cylinder
        if (s_last >= std::max(0.0f, s_in) &&
            origin_height - s_last * descent <= region.volume_height) {
          continue;  // it crosses the working volume: the object may be there
        }
      }
      row[x] = s_top;
    }
  }
  return depth;
}

}  // namespace mvs
