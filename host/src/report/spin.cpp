#include "report/spin.h"

#include <webp/encode.h>
#include <webp/mux.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "mesh/depth_buffer.h"

namespace report {
namespace {

const cv::Vec3b kBackground(246, 244, 243);  // BGR of the page's #f3f4f6

struct Box {
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity());
  Eigen::Vector3f hi = -lo;
  void add(const Eigen::Vector3f& p) { lo = lo.cwiseMin(p), hi = hi.cwiseMax(p); }
};

// The camera of frame `i`: round the box's vertical axis (z up), looking at its centre from
// `elevation` above, far enough for its diagonal to fit the narrower side of the frame.
struct SpinCamera {
  Eigen::Matrix3d rotation;  // world to camera
  Eigen::Vector3d center;
  Eigen::Matrix<double, 3, 4> projection;
};

SpinCamera camera_for(const Box& box, int i, const SpinOptions& o) {
  const Eigen::Vector3d target = ((box.lo + box.hi) / 2).cast<double>();
  const double diagonal = std::max(1e-9, double((box.hi - box.lo).norm()));
  const double focal = 0.5 * std::min(o.width, o.height) / std::tan(0.5 * 30 * M_PI / 180);
  const double distance = 0.85 * diagonal / 2 / std::tan(0.5 * 30 * M_PI / 180);
  const double azimuth = 2 * M_PI * i / o.frames - M_PI / 2;  // the first from -y, like the page
  const double elevation = o.elevation_deg * M_PI / 180;
  SpinCamera c;
  c.center = target + distance * Eigen::Vector3d(std::cos(elevation) * std::cos(azimuth),
                                                 std::cos(elevation) * std::sin(azimuth),
                                                 std::sin(elevation));
  const Eigen::Vector3d forward = (target - c.center).normalized();
  const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d down = forward.cross(right);
  c.rotation.row(0) = right, c.rotation.row(1) = down, c.rotation.row(2) = forward;
  Eigen::Matrix3d k;
  k << focal, 0, o.width / 2.0, 0, focal, o.height / 2.0, 0, 0, 1;
  Eigen::Matrix<double, 3, 4> rt;
  rt << c.rotation, -c.rotation * c.center;
  c.projection = k * rt;
  return c;
}

cloud::Color face_color(const cloud::TriangleMesh& mesh, const Eigen::Vector3i& f) {
  if (mesh.colors.empty()) return {190, 190, 190};
  cloud::Color out;
  for (int ch = 0; ch < 3; ++ch) {
    out[ch] = uint8_t((int(mesh.colors[size_t(f[0])][ch]) + mesh.colors[size_t(f[1])][ch] +
                       mesh.colors[size_t(f[2])][ch]) /
                      3);
  }
  return out;
}

}  // namespace

std::vector<cv::Mat> spin_frames(const cloud::TriangleMesh& mesh, const SpinOptions& options) {
  Box box;
  for (const Eigen::Vector3f& v : mesh.vertices) box.add(v);
  std::vector<Eigen::Vector3d> normals;  // per face, unit
  normals.reserve(mesh.triangles.size());
  for (const Eigen::Vector3i& f : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[size_t(f[0])].cast<double>();
    const Eigen::Vector3d n = (mesh.vertices[size_t(f[1])].cast<double>() - a)
                                  .cross(mesh.vertices[size_t(f[2])].cast<double>() - a);
    normals.push_back(n.norm() > 0 ? n.normalized() : Eigen::Vector3d::Zero());
  }
  std::vector<cv::Mat> frames;
  for (int i = 0; i < options.frames; ++i) {
    const SpinCamera camera = camera_for(box, i, options);
    cv::Mat faces;
    mesh::depth_buffer(mesh, camera.projection, options.width, options.height, &faces);
    cv::Mat frame(options.height, options.width, CV_8UC3, cv::Scalar(kBackground));
    for (int y = 0; y < frame.rows; ++y) {
      for (int x = 0; x < frame.cols; ++x) {
        const int t = faces.at<int>(y, x);
        if (t < 0) continue;
        const Eigen::Vector3i& f = mesh.triangles[size_t(t)];
        const Eigen::Vector3d to_eye =
            (camera.center - mesh.vertices[size_t(f[0])].cast<double>()).normalized();
        // A light at the viewer, both sides lit (an open mesh shows its inside too).
        const double shade = 0.3 + 0.7 * std::abs(normals[size_t(t)].dot(to_eye));
        const cloud::Color c = face_color(mesh, f);
        frame.at<cv::Vec3b>(y, x) =
            cv::Vec3b(uint8_t(c[2] * shade), uint8_t(c[1] * shade), uint8_t(c[0] * shade));
      }
    }
    frames.push_back(frame);
  }
  return frames;
}

std::vector<cv::Mat> spin_frames(const cloud::PointCloud& cloud, const SpinOptions& options) {
  Box box;
  for (const Eigen::Vector3f& p : cloud.points) box.add(p);
  std::vector<cv::Mat> frames;
  for (int i = 0; i < options.frames; ++i) {
    const SpinCamera camera = camera_for(box, i, options);
    cv::Mat frame(options.height, options.width, CV_8UC3, cv::Scalar(kBackground));
    cv::Mat depth(options.height, options.width, CV_32F,
                  cv::Scalar(std::numeric_limits<float>::infinity()));
    for (size_t p = 0; p < cloud.size(); ++p) {
      const Eigen::Vector3d h = camera.projection * cloud.points[p].cast<double>().homogeneous();
      if (h.z() <= 0) continue;
      const int px = int(h.x() / h.z()), py = int(h.y() / h.z());
      const cloud::Color c = cloud.has_colors() ? cloud.colors[p] : cloud::Color{190, 190, 190};
      for (int y = py - 1; y <= py + 1; ++y) {  // a 2-pixel splat
        for (int x = px - 1; x <= px + 1; ++x) {
          if (x < 0 || y < 0 || x >= frame.cols || y >= frame.rows) continue;
          float& z = depth.at<float>(y, x);
          if (h.z() >= z) continue;
          z = float(h.z());
          frame.at<cv::Vec3b>(y, x) = cv::Vec3b(c[2], c[1], c[0]);
        }
      }
    }
    frames.push_back(frame);
  }
  return frames;
}

std::string encode_webp_animation(const std::vector<cv::Mat>& frames, const SpinOptions& options) {
  if (frames.empty()) throw std::runtime_error("no frames to encode");
  WebPAnimEncoderOptions anim;
  if (!WebPAnimEncoderOptionsInit(&anim)) throw std::runtime_error("libwebpmux: version mismatch");
  anim.anim_params.loop_count = 0;  // for ever
  const std::unique_ptr<WebPAnimEncoder, void (*)(WebPAnimEncoder*)> encoder(
      WebPAnimEncoderNew(frames[0].cols, frames[0].rows, &anim), WebPAnimEncoderDelete);
  if (!encoder) throw std::runtime_error("libwebpmux: cannot start an animation");
  WebPConfig config;
  if (!WebPConfigInit(&config)) throw std::runtime_error("libwebp: version mismatch");
  config.quality = options.quality;
  int timestamp = 0;
  for (const cv::Mat& frame : frames) {
    WebPPicture picture;
    if (!WebPPictureInit(&picture)) throw std::runtime_error("libwebp: version mismatch");
    picture.width = frame.cols;
    picture.height = frame.rows;
    picture.use_argb = 1;
    const bool imported = WebPPictureImportBGR(&picture, frame.data, int(frame.step));
    const bool added = imported && WebPAnimEncoderAdd(encoder.get(), &picture, timestamp, &config);
    WebPPictureFree(&picture);
    if (!added)
      throw std::runtime_error(std::string("libwebpmux: ") +
                               WebPAnimEncoderGetError(encoder.get()));
    timestamp += options.frame_ms;
  }
  WebPAnimEncoderAdd(encoder.get(), nullptr, timestamp, nullptr);  // the end
  WebPData data;
  WebPDataInit(&data);
  if (!WebPAnimEncoderAssemble(encoder.get(), &data)) {
    throw std::runtime_error(std::string("libwebpmux: ") + WebPAnimEncoderGetError(encoder.get()));
  }
  std::string bytes(reinterpret_cast<const char*>(data.bytes), data.size);
  WebPDataClear(&data);
  return bytes;
}

}  // namespace report
