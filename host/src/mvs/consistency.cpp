#include "mvs/consistency.h"

#include <tbb/parallel_for.h>

#include <cmath>

namespace mvs {

std::vector<DepthNormalMap> geometric_filter(const std::vector<View>& views,
                                             const std::vector<DepthNormalMap>& maps,
                                             const std::vector<std::vector<size_t>>& sources,
                                             const ConsistencyOptions& options) {
  std::vector<DepthNormalMap> out(maps.size());
  for (size_t v = 0; v < views.size(); ++v) {
    const View& ref = views[v];
    const DepthNormalMap& map = maps[v];
    out[v].depth = map.depth.clone();
    out[v].normal = map.normal.clone();
    out[v].cost = map.cost.clone();
    const Eigen::Matrix3f K_inv = ref.K.inverse(), R_inv = ref.R.transpose();
    tbb::parallel_for(0, map.depth.rows, [&](int y) {
      for (int x = 0; x < map.depth.cols; ++x) {
        const float d = map.depth.at<float>(y, x);
        if (d <= 0) continue;
        const Eigen::Vector3f world = R_inv * (d * K_inv * Eigen::Vector3f(x, y, 1) - ref.t);
        size_t confirmed = 0;
        for (size_t s : sources[v]) {
          const View& src = views[s];
          const Eigen::Vector3f p = src.project(world);
          const int u = int(std::lround(p.x())), w = int(std::lround(p.y()));
          if (p.z() <= 0 || u < 0 || w < 0 || u >= src.width() || w >= src.height()) continue;
          const float ds = maps[s].depth.at<float>(w, u);
          if (ds <= 0) continue;
          const Eigen::Vector3f back =
              src.R.transpose() * (ds * src.K.inverse() * Eigen::Vector3f(u, w, 1) - src.t);
          const Eigen::Vector3f q = ref.project(back);
          const float reprojection = std::hypot(q.x() - float(x), q.y() - float(y));
          if (reprojection <= options.max_reprojection_px &&
              std::abs(q.z() - d) <= options.max_relative_depth * d) {
            ++confirmed;
          }
        }
        if (confirmed < options.min_views) {
          out[v].depth.at<float>(y, x) = 0;
          out[v].normal.at<cv::Vec3f>(y, x) = cv::Vec3f(0, 0, 0);
        }
      }
    });
  }
  return out;
}

}  // namespace mvs
