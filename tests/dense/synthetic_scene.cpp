#include "synthetic_scene.h"

#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <fstream>

#include "colmap/model.h"
#include "util/process.h"

namespace dense_test {
namespace {

// Smooth, non-repeating grey texture on the surface (periods of about 5 to 40 pixels).
float texture(const Eigen::Vector3f& p) {
  const float a = std::sin(41 * p.x() + 3 * std::cos(23 * p.y())) * std::cos(37 * p.z() + 1.3f);
  const float b = std::sin(97 * p.y() + 2 * std::sin(61 * p.z())) * std::cos(89 * p.x());
  const float c = std::sin(173 * p.z() + 131 * p.x() - 59 * p.y());
  return 0.5f + 0.22f * a + 0.15f * b + 0.08f * c;
}

// Distance along the ray C + s d to the sphere, or -1.
float hit(const Eigen::Vector3f& C, const Eigen::Vector3f& d, const Sphere& s) {
  const Eigen::Vector3f oc = C - s.centre;
  const float a = d.squaredNorm(), b = 2 * oc.dot(d), c = oc.squaredNorm() - s.radius * s.radius;
  const float disc = b * b - 4 * a * c;
  if (disc < 0) return -1;
  return (-b - std::sqrt(disc)) / (2 * a);
}

}  // namespace

mvs::View ring_view(float angle_deg, float distance, int width, int height, const Sphere& sphere) {
  mvs::View view;
  const float a = angle_deg * float(M_PI) / 180;
  const Eigen::Vector3f C(distance * std::sin(a), -0.1f * distance, -distance * std::cos(a));
  const Eigen::Vector3f z = (sphere.centre - C).normalized();
  const Eigen::Vector3f x = Eigen::Vector3f(0, 1, 0).cross(z).normalized() * -1;
  const Eigen::Vector3f y = z.cross(x);
  view.R.row(0) = x;
  view.R.row(1) = y;
  view.R.row(2) = z;
  view.t = -view.R * C;
  const float f = 1.25f * float(width);
  view.K << f, 0, 0.5f * float(width) - 0.5f, 0, f, 0.5f * float(height) - 0.5f, 0, 0, 1;
  char name[32];
  std::snprintf(name, sizeof name, "view%03d.png", int(std::lround(angle_deg * 10)) + 5000);
  view.name = name;
  view.gray = cv::Mat::zeros(height, width, CV_32F);
  const Eigen::Matrix3f K_inv = view.K.inverse();
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      // 2x2 supersampling against aliasing.
      float sum = 0;
      for (int s = 0; s < 4; ++s) {
        const Eigen::Vector3f d =
            view.R.transpose() *
            (K_inv * Eigen::Vector3f(u - 0.25f + 0.5f * (s & 1), v - 0.25f + 0.5f * (s >> 1), 1));
        const float along = hit(C, d, sphere);
        if (along > 0) sum += texture(C + along * d);
      }
      view.gray.at<float>(v, u) = sum / 4;
    }
  }
  return view;
}

mvs::DepthNormalMap true_maps(const mvs::View& view, const Sphere& sphere) {
  mvs::DepthNormalMap maps;
  maps.depth = cv::Mat::zeros(view.height(), view.width(), CV_32F);
  maps.normal = cv::Mat::zeros(view.height(), view.width(), CV_32FC3);
  const Eigen::Vector3f C = view.center();
  const Eigen::Matrix3f K_inv = view.K.inverse();
  for (int v = 0; v < view.height(); ++v) {
    for (int u = 0; u < view.width(); ++u) {
      const Eigen::Vector3f ray = K_inv * Eigen::Vector3f(u, v, 1);
      const float s = hit(C, view.R.transpose() * ray, sphere);
      if (s <= 0) continue;
      maps.depth.at<float>(v, u) = s;  // ray has z = 1: s is the depth
      const Eigen::Vector3f n = view.R * ((C + s * view.R.transpose() * ray) - sphere.centre);
      const Eigen::Vector3f unit = n.normalized();
      maps.normal.at<cv::Vec3f>(v, u) = cv::Vec3f(unit.x(), unit.y(), unit.z());
    }
  }
  return maps;
}

bool write_workspace(const std::vector<mvs::View>& views, const Sphere& sphere, bool with_points,
                     const std::filesystem::path& root) {
  if (!util::find_program("colmap")) return false;
  namespace fs = std::filesystem;
  fs::create_directories(root / "images");
  fs::create_directories(root / "stereo" / "depth_maps");
  fs::create_directories(root / "stereo" / "normal_maps");
  colmap::Model model;
  std::ofstream fusion(root / "stereo" / "fusion.cfg"), pm(root / "stereo" / "patch-match.cfg");
  for (size_t i = 0; i < views.size(); ++i) {
    const mvs::View& v = views[i];
    cv::Mat gray8;
    v.gray.convertTo(gray8, CV_8U, 255);
    cv::imwrite((root / "images" / v.name).string(), gray8);
    colmap::Camera camera;
    camera.id = uint32_t(i + 1);
    camera.model = colmap::CameraModel::kPinhole;
    camera.width = uint64_t(v.width());
    camera.height = uint64_t(v.height());
    camera.params = {v.K(0, 0), v.K(1, 1), v.K(0, 2), v.K(1, 2)};
    model.cameras[camera.id] = camera;
    colmap::Image image;
    image.id = camera.id;
    image.camera_id = camera.id;
    image.name = v.name;
    image.rotation = Eigen::Quaterniond(v.R.cast<double>());
    image.translation = v.t.cast<double>();
    model.images[image.id] = image;
    fusion << v.name << '\n';
    pm << v.name << "\n__auto__, 4\n";
  }
  if (with_points) {
    // Points spread over the sphere (Fibonacci lattice), tracked in the views that see them.
    for (int k = 0; k < 400; ++k) {
      const float z = 1 - 2 * (k + 0.5f) / 400, r = std::sqrt(1 - z * z), a = 2.39996f * k;
      const Eigen::Vector3f n(r * std::cos(a), z, r * std::sin(a));
      const Eigen::Vector3f X = sphere.centre + sphere.radius * n;
      colmap::Point3D point;
      point.id = uint64_t(k + 1);
      point.xyz = X.cast<double>();
      for (size_t i = 0; i < views.size(); ++i) {
        const Eigen::Vector3f p = views[i].project(X), to_camera = views[i].center() - X;
        if (n.dot(to_camera.normalized()) < 0.2f || p.x() < 0 || p.y() < 0 ||
            p.x() >= views[i].width() || p.y() >= views[i].height()) {
          continue;
        }
        colmap::Image& image = model.images[uint32_t(i + 1)];
        image.observations.push_back({p.head<2>().cast<double>(), point.id});
        point.track.push_back({image.id, uint32_t(image.observations.size() - 1)});
      }
      if (point.track.size() >= 2) model.points[point.id] = point;
    }
  }
  fs::create_directories(root / "sparse-text");
  colmap::write_text_model(model, root / "sparse-text");
  fs::create_directories(root / "sparse");
  const auto result = util::run_process({"colmap", "model_converter", "--input_path",
                                         (root / "sparse-text").string(), "--output_path",
                                         (root / "sparse").string(), "--output_type", "BIN"});
  return result && result->exit_code == 0;
}

}  // namespace dense_test
