#include "colmap/model.h"

#include <cstring>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <stdexcept>

namespace colmap {
namespace fs = std::filesystem;

namespace {

// Little-endian reader over a whole file, with bounds checks (x86 and ARM hosts are little-endian).
class BinaryReader {
 public:
  explicit BinaryReader(const fs::path& path) : path_(path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path.string() + ": cannot be read");
    data_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }

  template <typename T>
  T read() {
    need(sizeof(T));
    T value;
    std::memcpy(&value, data_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return value;
  }

  std::string read_string() {
    const size_t end = data_.find('\0', pos_);
    if (end == std::string::npos) fail("unterminated name");
    std::string text = data_.substr(pos_, end - pos_);
    pos_ = end + 1;
    return text;
  }

  // A count that must fit in the bytes left, each item taking at least `min_item_bytes`.
  uint64_t read_count(size_t min_item_bytes) {
    const uint64_t count = read<uint64_t>();
    if (count > (data_.size() - pos_) / min_item_bytes) fail("count larger than the file");
    return count;
  }

  void expect_end() const {
    if (pos_ != data_.size()) fail("trailing bytes");
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(path_.string() + ": " + what + " at byte " + std::to_string(pos_));
  }

 private:
  void need(size_t bytes) const {
    if (data_.size() - pos_ < bytes) fail("truncated");
  }

  fs::path path_;
  std::string data_;
  size_t pos_ = 0;
};

void read_cameras(const fs::path& path, Model& model) {
  BinaryReader in(path);
  const uint64_t count = in.read_count(24);
  for (uint64_t i = 0; i < count; ++i) {
    Camera camera;
    camera.id = in.read<uint32_t>();
    const int model_id = in.read<int32_t>();
    camera.width = in.read<uint64_t>();
    camera.height = in.read<uint64_t>();
    size_t param_count = 0;
    try {
      param_count = camera_model_param_count(model_id);
    } catch (const std::exception& e) {
      in.fail(e.what());
    }
    camera.model = static_cast<CameraModel>(model_id);
    for (size_t p = 0; p < param_count; ++p) camera.params.push_back(in.read<double>());
    model.cameras[camera.id] = camera;
  }
  in.expect_end();
}

void read_images(const fs::path& path, Model& model) {
  BinaryReader in(path);
  const uint64_t count = in.read_count(72);
  for (uint64_t i = 0; i < count; ++i) {
    Image image;
    image.id = in.read<uint32_t>();
    const double qw = in.read<double>(), qx = in.read<double>(), qy = in.read<double>(),
                 qz = in.read<double>();
    image.rotation = Eigen::Quaterniond(qw, qx, qy, qz).normalized();
    for (int k = 0; k < 3; ++k) image.translation[k] = in.read<double>();
    image.camera_id = in.read<uint32_t>();
    image.name = in.read_string();
    if (model.cameras.count(image.camera_id) == 0) in.fail("image " + image.name + ": no camera");
    const uint64_t points = in.read_count(24);
    image.observations.resize(points);
    for (Observation& obs : image.observations) {
      obs.xy.x() = in.read<double>();
      obs.xy.y() = in.read<double>();
      obs.point3d_id = in.read<uint64_t>();
    }
    model.images[image.id] = std::move(image);
  }
  in.expect_end();
}

void read_points(const fs::path& path, Model& model) {
  BinaryReader in(path);
  const uint64_t count = in.read_count(51);
  for (uint64_t i = 0; i < count; ++i) {
    Point3D point;
    point.id = in.read<uint64_t>();
    for (int k = 0; k < 3; ++k) point.xyz[k] = in.read<double>();
    for (int k = 0; k < 3; ++k) point.rgb[k] = in.read<uint8_t>();
    point.error = in.read<double>();
    point.track.resize(in.read_count(8));
    for (TrackElement& element : point.track) {
      element.image_id = in.read<uint32_t>();
      element.point2d_index = in.read<uint32_t>();
      const auto image = model.images.find(element.image_id);
      if (image == model.images.end() ||
          element.point2d_index >= image->second.observations.size()) {
        in.fail("point " + std::to_string(point.id) + " observed by an unknown image or point");
      }
    }
    model.points[point.id] = std::move(point);
  }
  in.expect_end();
}

}  // namespace

std::string camera_model_name(CameraModel model) {
  switch (model) {
    case CameraModel::kSimplePinhole:
      return "SIMPLE_PINHOLE";
    case CameraModel::kPinhole:
      return "PINHOLE";
    case CameraModel::kSimpleRadial:
      return "SIMPLE_RADIAL";
    case CameraModel::kRadial:
      return "RADIAL";
    case CameraModel::kOpenCv:
      return "OPENCV";
  }
  throw std::runtime_error("camera model id " + std::to_string(static_cast<int>(model)) +
                           " is not supported");
}

CameraModel camera_model_from_name(const std::string& name) {
  for (int id = 0; id <= static_cast<int>(CameraModel::kOpenCv); ++id) {
    if (camera_model_name(static_cast<CameraModel>(id)) == name)
      return static_cast<CameraModel>(id);
  }
  throw std::runtime_error("camera model " + name + " is not supported");
}

size_t camera_model_param_count(int model_id) {
  // SIMPLE_PINHOLE .. THIN_PRISM_FISHEYE, in COLMAP's id order.
  static const size_t kCounts[] = {3, 4, 4, 5, 8, 8, 12, 5, 4, 5, 12};
  if (model_id < 0 || model_id >= static_cast<int>(std::size(kCounts))) {
    throw std::runtime_error("unknown camera model id " + std::to_string(model_id));
  }
  return kCounts[model_id];
}

Eigen::Vector2d Camera::project(const Eigen::Vector3d& p) const {
  const double u = p.x() / p.z(), v = p.y() / p.z();
  const double r2 = u * u + v * v;
  const std::vector<double>& k = params;
  switch (model) {
    case CameraModel::kSimplePinhole:
      return {k[0] * u + k[1], k[0] * v + k[2]};
    case CameraModel::kPinhole:
      return {k[0] * u + k[2], k[1] * v + k[3]};
    case CameraModel::kSimpleRadial: {
      const double scale = 1 + k[3] * r2;
      return {k[0] * u * scale + k[1], k[0] * v * scale + k[2]};
    }
    case CameraModel::kRadial: {
      const double scale = 1 + k[3] * r2 + k[4] * r2 * r2;
      return {k[0] * u * scale + k[1], k[0] * v * scale + k[2]};
    }
    case CameraModel::kOpenCv: {
      const double radial = k[4] * r2 + k[5] * r2 * r2;
      const double du = u * radial + 2 * k[6] * u * v + k[7] * (r2 + 2 * u * u);
      const double dv = v * radial + 2 * k[7] * u * v + k[6] * (r2 + 2 * v * v);
      return {k[0] * (u + du) + k[2], k[1] * (v + dv) + k[3]};
    }
  }
  throw std::runtime_error("camera " + std::to_string(id) + ": model " +
                           std::to_string(static_cast<int>(model)) + " cannot be projected");
}

bool has_binary_model(const fs::path& dir) {
  return fs::is_regular_file(dir / "cameras.bin") && fs::is_regular_file(dir / "images.bin") &&
         fs::is_regular_file(dir / "points3D.bin");
}

Model read_binary_model(const fs::path& dir) {
  Model model;
  read_cameras(dir / "cameras.bin", model);
  for (const auto& [id, camera] : model.cameras) {
    if (static_cast<int>(camera.model) > static_cast<int>(CameraModel::kOpenCv)) {
      throw std::runtime_error((dir / "cameras.bin").string() + ": camera " + std::to_string(id) +
                               " has a model this program does not project");
    }
  }
  read_images(dir / "images.bin", model);
  read_points(dir / "points3D.bin", model);
  return model;
}

void write_text_model(const Model& model, const fs::path& dir) {
  fs::create_directories(dir);
  auto open = [&dir](const char* name) {
    std::ofstream out(dir / name);
    if (!out) throw std::runtime_error((dir / name).string() + ": cannot be written");
    out << std::setprecision(17);
    return out;
  };
  std::ofstream cameras = open("cameras.txt");
  for (const auto& [id, camera] : model.cameras) {
    cameras << id << ' ' << camera_model_name(camera.model) << ' ' << camera.width << ' '
            << camera.height;
    for (double p : camera.params) cameras << ' ' << p;
    cameras << '\n';
  }
  std::ofstream images = open("images.txt");
  for (const auto& [id, image] : model.images) {
    if (image.name.find_first_of(" \t\n") != std::string::npos) {
      throw std::runtime_error("image name with white space cannot go in a text model: " +
                               image.name);
    }
    const Eigen::Quaterniond& q = image.rotation;
    const Eigen::Vector3d& t = image.translation;
    images << id << ' ' << q.w() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z() << ' ' << t.x()
           << ' ' << t.y() << ' ' << t.z() << ' ' << image.camera_id << ' ' << image.name << '\n';
    const char* separator = "";
    for (const Observation& obs : image.observations) {
      images << separator << obs.xy.x() << ' ' << obs.xy.y() << ' '
             << (obs.point3d_id == Observation::kNoPoint ? -1
                                                         : static_cast<int64_t>(obs.point3d_id));
      separator = " ";
    }
    images << '\n';
  }
  std::ofstream points = open("points3D.txt");
  for (const auto& [id, point] : model.points) {
    points << id << ' ' << point.xyz.x() << ' ' << point.xyz.y() << ' ' << point.xyz.z() << ' '
           << int(point.rgb[0]) << ' ' << int(point.rgb[1]) << ' ' << int(point.rgb[2]) << ' '
           << point.error;
    for (const TrackElement& element : point.track) {
      points << ' ' << element.image_id << ' ' << element.point2d_index;
    }
    points << '\n';
  }
  for (std::ofstream* out : {&cameras, &images, &points}) {
    out->flush();
    if (!*out) throw std::runtime_error(dir.string() + ": writing the text model failed");
  }
}

}  // namespace colmap
