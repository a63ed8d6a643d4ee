#include "report/viewer_payload.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <vector>

#include "util/base64.h"

namespace report {
using nlohmann::json;

namespace {

json cloud_json(const cloud::PointCloud& cloud, size_t max_points) {
  const size_t n = cloud.size();
  const size_t kept = std::min(n, std::max<size_t>(max_points, 1));
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(INFINITY), hi = -lo;
  for (const Eigen::Vector3f& p : cloud.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const Eigen::Vector3f span = (hi - lo).cwiseMax(Eigen::Vector3f::Constant(1e-9f));
  std::vector<uint16_t> positions;
  std::vector<uint8_t> colors;
  positions.reserve(3 * kept);
  colors.reserve(3 * kept);
  for (size_t k = 0; k < kept; ++k) {
    // Evenly through the file: fusion writes the points view by view, so every part stays.
    const size_t i = kept == n ? k : k * n / kept;
    const Eigen::Vector3f q = (cloud.points[i] - lo).cwiseQuotient(span) * 65535.0f;
    for (int a = 0; a < 3; ++a)
      positions.push_back(static_cast<uint16_t>(std::lround(std::clamp(q[a], 0.0f, 65535.0f))));
    const cloud::Color c = cloud.has_colors() ? cloud.colors[i] : cloud::Color{200, 200, 200};
    colors.insert(colors.end(), c.begin(), c.end());
  }
  return {{"count", kept},
          {"total", n},
          {"min", {lo.x(), lo.y(), lo.z()}},
          {"max", {hi.x(), hi.y(), hi.z()}},
          {"positions", util::base64_encode(positions.data(), positions.size() * 2)},
          {"colors", util::base64_encode(colors.data(), colors.size())}};
}

}  // namespace

json viewer_payload(const ReportData& data, const ViewerOptions& options) {
  json payload = {{"units", data.units}, {"platter_frame", data.frame.has_value()}};
  // Without a dense cloud (a sparse-only or failed dense stage) the sparse model's points.
  if (data.cloud && !data.cloud->empty()) {
    payload["cloud"] = cloud_json(*data.cloud, options.max_points);
    payload["cloud"]["kind"] = "dense";
  } else if (!data.sparse_points.empty()) {
    payload["cloud"] = cloud_json(data.sparse_points, options.max_points);
    payload["cloud"]["kind"] = "sparse";
  }
  std::map<std::string, std::optional<double>> errors;
  for (const Shot& shot : data.shots) errors[shot.name] = shot.angle_error_deg;
  json views = json::array();
  for (const ViewPose& v : data.views) {
    json axes = json::array();
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector3d axis = v.camera_to_world.col(c);
      axes.push_back({axis.x(), axis.y(), axis.z()});
    }
    const auto error = errors.find(v.name);
    views.push_back(
        {{"name", v.name},
         {"center", {v.center.x(), v.center.y(), v.center.z()}},
         {"axes", axes},
         {"half_width", v.half_width},
         {"half_height", v.half_height},
         {"angle_error_deg",
          error != errors.end() && error->second ? json(*error->second) : json(nullptr)}});
  }
  payload["views"] = views;
  if (options.mesh && data.glb) {
    payload["glb"] = util::base64_encode(*data.glb);
    payload["glb_units_per_metre"] = data.frame ? 1000.0 : 1.0;  // glTF counts in metres
  }
  return payload;
}

}  // namespace report
