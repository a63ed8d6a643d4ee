#include "sfm/reference_poses.h"

#include <Eigen/Dense>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace sfm {

std::vector<ReferenceView> parse_reference_views(const std::string& text,
                                                 const std::string& source) {
  std::istringstream in(text);
  size_t count = 0;
  if (!(in >> count) || count == 0) throw std::runtime_error(source + ": no view count");
  std::vector<ReferenceView> views(count);
  for (size_t v = 0; v < count; ++v) {
    ReferenceView& view = views[v];
    double t[3];
    bool ok = static_cast<bool>(in >> view.name);
    for (int i = 0; i < 9 && ok; ++i) ok = static_cast<bool>(in >> view.k(i / 3, i % 3));
    for (int i = 0; i < 9 && ok; ++i)
      ok = static_cast<bool>(in >> view.pose.rotation(i / 3, i % 3));
    for (int i = 0; i < 3 && ok; ++i) ok = static_cast<bool>(in >> t[i]);
    if (!ok) throw std::runtime_error(source + ": view " + std::to_string(v + 1) + " incomplete");
    view.pose.translation = Eigen::Vector3d(t[0], t[1], t[2]);
    const Eigen::Matrix3d& r = view.pose.rotation;
    if ((r * r.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-4 || r.determinant() < 0) {
      throw std::runtime_error(source + ": view " + view.name + " has no rotation matrix");
    }
  }
  return views;
}

std::vector<ReferenceView> read_reference_views(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_reference_views(text.str(), path.string());
}

scanfolder::CameraIntrinsics intrinsics_from_k(const Eigen::Matrix3d& k, int width, int height) {
  scanfolder::CameraIntrinsics camera;
  camera.model = "PINHOLE";
  camera.width = width;
  camera.height = height;
  camera.fx = k(0, 0);
  camera.fy = k(1, 1);
  camera.cx = k(0, 2);
  camera.cy = k(1, 2);
  return camera;
}

}  // namespace sfm
