#include "mvs/view_selection.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace mvs {
namespace {

float angle_deg(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  const float c = a.normalized().dot(b.normalized());
  return std::acos(std::clamp(c, -1.0f, 1.0f)) * 180.0f / float(M_PI);
}

// Weight of a triangulation angle: nothing outside the useful range, most near the best angle.
float angle_weight(float angle, const SelectionOptions& o) {
  if (angle < o.min_angle_deg || angle > o.max_angle_deg) return 0;
  const float spread = std::max(o.best_angle_deg - o.min_angle_deg, 1.0f);
  return std::exp(-0.5f * std::pow((angle - o.best_angle_deg) / spread, 2.0f));
}

Eigen::Vector3f scene_centre(const Workspace& ws) {
  Eigen::Vector3f c = Eigen::Vector3f::Zero();
  if (!ws.points.empty()) {
    for (int k = 0; k < 3; ++k) {
      std::vector<float> values;
      for (const auto& p : ws.points) values.push_back(p[k]);
      std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
      c[k] = values[values.size() / 2];
    }
    return c;
  }
  // No points: the spot nearest to every optical axis (least squares).
  Eigen::Matrix3f A = Eigen::Matrix3f::Zero();
  Eigen::Vector3f b = Eigen::Vector3f::Zero();
  for (const View& v : ws.views) {
    const Eigen::Vector3f d = v.R.row(2).transpose();
    const Eigen::Matrix3f P = Eigen::Matrix3f::Identity() - d * d.transpose();
    A += P;
    b += P * v.center();
  }
  return A.ldlt().solve(b);
}

}  // namespace

std::vector<std::vector<size_t>> select_sources(const Workspace& ws,
                                                const SelectionOptions& options) {
  const size_t n = ws.views.size();
  const Eigen::Vector3f centre = scene_centre(ws);
  std::vector<std::vector<float>> score(n, std::vector<float>(n, 0));
  // Shared sparse points, each weighted by its triangulation angle in the pair.
  for (size_t p = 0; p < ws.points.size(); ++p) {
    const auto& seen = ws.point_views[p];
    for (size_t a = 0; a < seen.size(); ++a) {
      for (size_t b = a + 1; b < seen.size(); ++b) {
        const float w = angle_weight(angle_deg(ws.views[seen[a]].center() - ws.points[p],
                                               ws.views[seen[b]].center() - ws.points[p]),
                                     options);
        score[seen[a]][seen[b]] += w;
        score[seen[b]][seen[a]] += w;
      }
    }
  }
  std::vector<std::vector<size_t>> sources(n);
  for (size_t r = 0; r < n; ++r) {
    std::vector<std::pair<float, size_t>> ranked;
    for (size_t s = 0; s < n; ++s) {
      if (s == r) continue;
      const float geometric = angle_weight(
          angle_deg(ws.views[r].center() - centre, ws.views[s].center() - centre), options);
      // Shared points rank first; geometry breaks ties and serves when there are none.
      const float value = score[r][s] + 1e-3f * geometric;
      if (value > 0) ranked.emplace_back(-value, s);
    }
    std::sort(ranked.begin(), ranked.end());
    for (size_t i = 0; i < ranked.size() && i < options.max_sources; ++i) {
      sources[r].push_back(ranked[i].second);
    }
  }
  return sources;
}

DepthRange depth_range(const Workspace& ws, size_t v) {
  const View& view = ws.views[v];
  std::vector<float> depths;
  for (const Eigen::Vector3f& point : ws.points) {
    const Eigen::Vector3f p = view.project(point);
    if (p.z() > 0 && p.x() >= 0 && p.y() >= 0 && p.x() < view.width() && p.y() < view.height()) {
      depths.push_back(p.z());
    }
  }
  if (depths.empty()) {
    // No sparse points (a workspace posed from known cameras): the scene centre's depth, +-40 %.
    const float centre = view.project(scene_centre(ws)).z();
    if (!(centre > 0)) {
      throw std::runtime_error("view " + view.name + " sees no sparse point: no depth range");
    }
    return {0.6f * centre, 1.4f * centre};
  }
  std::sort(depths.begin(), depths.end());
  const float low = depths[depths.size() / 100], high = depths[depths.size() * 99 / 100];
  return {0.8f * low, 1.2f * high};
}

}  // namespace mvs
