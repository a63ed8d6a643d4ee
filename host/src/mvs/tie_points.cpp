#include "mvs/tie_points.h"

#include <cmath>

#include "colmap/model.h"

namespace mvs {
namespace fs = std::filesystem;

size_t write_tie_points(const Workspace& ws, const std::vector<DepthNormalMap>& maps,
                        const std::vector<std::vector<size_t>>& sources,
                        const ConsistencyOptions& options, int step) {
  const fs::path sparse = ws.root / "sparse";
  colmap::Model model = colmap::read_binary_model(sparse);
  std::vector<colmap::Image*> images;  // in the workspace's view order
  for (auto& [id, image] : model.images) images.push_back(&image);
  uint64_t next_id = 1;
  for (const auto& [id, point] : model.points) next_id = std::max(next_id, id + 1);
  // Observations in the model camera's pixels, which may be larger than the dense images.
  auto observe = [&](size_t v, const Eigen::Vector3f& xy, uint64_t point_id) {
    colmap::Image& image = *images[v];
    const colmap::Camera& camera = model.cameras.at(image.camera_id);
    const Eigen::Vector2d scale(double(camera.width) / ws.views[v].width(),
                                double(camera.height) / ws.views[v].height());
    image.observations.push_back({xy.head<2>().cast<double>().cwiseProduct(scale), point_id});
    return colmap::TrackElement{image.id, uint32_t(image.observations.size() - 1)};
  };
  size_t added = 0;
  for (size_t v = 0; v < ws.views.size(); ++v) {
    const View& ref = ws.views[v];
    const Eigen::Matrix3f K_inv = ref.K.inverse();
    for (int y = step / 2; y < maps[v].depth.rows; y += step) {
      for (int x = step / 2; x < maps[v].depth.cols; x += step) {
        const float d = maps[v].depth.at<float>(y, x);
        if (d <= 0) continue;
        const Eigen::Vector3f world =
            ref.R.transpose() * (d * K_inv * Eigen::Vector3f(x, y, 1) - ref.t);
        colmap::Point3D point;
        point.id = next_id;
        point.xyz = world.cast<double>();
        for (size_t s : sources[v]) {
          const Eigen::Vector3f p = ws.views[s].project(world);
          const int u = int(std::lround(p.x())), w = int(std::lround(p.y()));
          if (p.z() <= 0 || u < 0 || w < 0 || u >= maps[s].depth.cols || w >= maps[s].depth.rows) {
            continue;
          }
          const float ds = maps[s].depth.at<float>(w, u);
          if (ds > 0 && std::abs(ds - p.z()) <= options.max_relative_depth * p.z()) {
            point.track.push_back(observe(s, p, point.id));
          }
        }
        if (point.track.empty()) continue;
        point.track.push_back(observe(v, Eigen::Vector3f(x, y, d), point.id));
        model.points[point.id] = point;
        ++next_id;
        ++added;
      }
    }
  }
  for (const char* name : {"cameras.bin", "images.bin", "points3D.bin"}) fs::remove(sparse / name);
  colmap::write_text_model(model, sparse);
  return added;
}

}  // namespace mvs
