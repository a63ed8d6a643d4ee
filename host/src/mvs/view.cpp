#include "mvs/view.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <map>
#include <stdexcept>

#include "colmap/model.h"

namespace mvs {

Eigen::Vector3f View::project(const Eigen::Vector3f& world) const {
  const Eigen::Vector3f c = K * (R * world + t);
  return {c.x() / c.z(), c.y() / c.z(), c.z()};
}

View half_size(const View& view) {
  View out;
  out.name = view.name;
  out.R = view.R;
  out.t = view.t;
  out.point_ids = view.point_ids;
  const cv::Size size((view.width() + 1) / 2, (view.height() + 1) / 2);
  cv::resize(view.gray, out.gray, size, 0, 0, cv::INTER_AREA);
  if (!view.mask.empty()) {
    cv::Mat coarse;
    cv::resize(view.mask, coarse, size, 0, 0, cv::INTER_AREA);
    out.mask = coarse > 127;
  }
  const float sx = float(size.width) / float(view.width());
  const float sy = float(size.height) / float(view.height());
  out.K = view.K;
  out.K.row(0) *= sx;
  out.K.row(1) *= sy;
  out.K(0, 2) = (view.K(0, 2) + 0.5f) * sx - 0.5f;
  out.K(1, 2) = (view.K(1, 2) + 0.5f) * sy - 0.5f;
  return out;
}

namespace {

Eigen::Matrix3f pinhole(const colmap::Camera& camera) {
  const std::vector<double>& p = camera.params;
  Eigen::Matrix3f K = Eigen::Matrix3f::Identity();
  if (camera.model == colmap::CameraModel::kSimplePinhole) {
    K << p[0], 0, p[1], 0, p[0], p[2], 0, 0, 1;
  } else if (camera.model == colmap::CameraModel::kPinhole) {
    K << p[0], 0, p[2], 0, p[1], p[3], 0, 0, 1;
  } else {
    throw std::runtime_error("camera " + std::to_string(camera.id) + " is " +
                             colmap::camera_model_name(camera.model) +
                             ", not a pinhole: the dense workspace must be undistorted");
  }
  return K;
}

}  // namespace

Workspace load_workspace(const std::filesystem::path& root) {
  const auto sparse = root / "sparse";
  if (!colmap::has_binary_model(sparse)) {
    throw std::runtime_error("no undistorted model in " + sparse.string() +
                             " (run colmap image_undistorter first)");
  }
  const colmap::Model model = colmap::read_binary_model(sparse);
  Workspace ws;
  ws.root = root;
  std::map<uint64_t, uint32_t> point_index;
  for (const auto& [id, point] : model.points) {
    point_index[id] = static_cast<uint32_t>(ws.points.size());
    ws.points.push_back(point.xyz.cast<float>());
  }
  ws.point_views.resize(ws.points.size());
  const bool has_masks = std::filesystem::is_directory(root / "masks");
  for (const auto& [id, image] : model.images) {
    View view;
    view.name = image.name;
    view.K = pinhole(model.cameras.at(image.camera_id));
    view.R = image.rotation.toRotationMatrix().cast<float>();
    view.t = image.translation.cast<float>();
    const auto path = root / "images" / image.name;
    const cv::Mat bgr = cv::imread(path.string(), cv::IMREAD_GRAYSCALE);
    if (bgr.empty()) throw std::runtime_error(path.string() + ": missing or not an image");
    bgr.convertTo(view.gray, CV_32F, 1.0 / 255);
    // image_undistorter --max_image_size shrinks the images, not the model's cameras: scale K as
    // COLMAP's own MVS does (Camera::Rescale).
    const colmap::Camera& camera = model.cameras.at(image.camera_id);
    view.K.row(0) *= float(bgr.cols) / float(camera.width);
    view.K.row(1) *= float(bgr.rows) / float(camera.height);
    if (has_masks) {
      const auto mask_path = root / "masks" / image.name;
      const cv::Mat mask = cv::imread(mask_path.string(), cv::IMREAD_GRAYSCALE);
      if (mask.empty()) throw std::runtime_error(mask_path.string() + ": missing mask");
      if (mask.size() != bgr.size()) throw std::runtime_error(mask_path.string() + ": wrong size");
      view.mask = mask > 127;
    }
    for (const colmap::Observation& obs : image.observations) {
      if (obs.point3d_id == colmap::Observation::kNoPoint) continue;
      const auto found = point_index.find(obs.point3d_id);
      if (found == point_index.end()) continue;
      view.point_ids.push_back(found->second);
      ws.point_views[found->second].push_back(static_cast<uint32_t>(ws.views.size()));
    }
    ws.views.push_back(std::move(view));
  }
  if (ws.views.size() < 2) throw std::runtime_error("the dense workspace has fewer than 2 views");
  return ws;
}

}  // namespace mvs
