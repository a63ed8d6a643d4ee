#include "camera/gpio_shutter_camera.h"

#include <gpiod.h>

#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <map>
#include <set>
#include <thread>

#include "camera/folder_camera.h"
#include "util/stop_signal.h"

namespace camera {
namespace {

class GpiodLine : public OutputLine {
 public:
  GpiodLine(const std::string& chip_name, unsigned offset, bool active_low)
      : name_(chip_name + ":" + std::to_string(offset)) {
    chip_ = gpiod_chip_open_lookup(chip_name.c_str());
    if (chip_ == nullptr)
      throw CameraError("cannot open GPIO chip " + chip_name + ": " + std::strerror(errno));
    line_ = gpiod_chip_get_line(chip_, offset);
    const int flags = active_low ? GPIOD_LINE_REQUEST_FLAG_ACTIVE_LOW : 0;
    if (line_ == nullptr ||
        gpiod_line_request_output_flags(line_, "scanhost-shutter", flags, 0) != 0) {
      const std::string why = std::strerror(errno);
      gpiod_chip_close(chip_);
      throw CameraError("cannot claim GPIO line " + name_ + " as an output: " + why);
    }
  }
  ~GpiodLine() override {
    gpiod_line_set_value(line_, 0);
    gpiod_line_release(line_);
    gpiod_chip_close(chip_);
  }
  void set(bool active) override {
    if (gpiod_line_set_value(line_, active ? 1 : 0) != 0) {
      throw CameraError("cannot set GPIO line " + name_ + ": " + std::strerror(errno));
    }
  }
  std::string describe() const override { return "gpio " + name_; }

 private:
  std::string name_;
  gpiod_chip* chip_ = nullptr;
  gpiod_line* line_ = nullptr;
};

// Keeps the shutter line inactive on every way out of a capture.
struct ReleaseOnExit {
  OutputLine& line;
  ~ReleaseOnExit() {
    try {
      line.set(false);
    } catch (const CameraError&) {
      // Nothing more can be done from a destructor; the next capture reports the failure.
    }
  }
};

bool is_jpeg_name(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".jpg" || ext == ".jpeg";
}

// A whole JPEG ends with the end-of-image marker FF D9.
bool ends_with_jpeg_eoi(const std::vector<uint8_t>& bytes) {
  return bytes.size() >= 2 && bytes[bytes.size() - 2] == 0xFF && bytes.back() == 0xD9;
}

}  // namespace

std::unique_ptr<OutputLine> open_gpiod_line(const std::string& chip, unsigned offset,
                                            bool active_low) {
  return std::make_unique<GpiodLine>(chip, offset, active_low);
}

GpioShutterCamera::GpioShutterCamera(std::unique_ptr<OutputLine> line,
                                     std::filesystem::path pickup_folder, ShutterOptions options)
    : line_(std::move(line)), pickup_folder_(std::move(pickup_folder)), options_(options) {
  if (!std::filesystem::is_directory(pickup_folder_)) {
    throw CameraError("image pickup folder " + pickup_folder_.string() + " does not exist");
  }
}

std::string GpioShutterCamera::describe() const {
  return line_->describe() + " shutter, images from " + pickup_folder_.string();
}

Frame GpioShutterCamera::capture() {
  const std::vector<std::filesystem::path> before_list = list_images(pickup_folder_);
  const std::set<std::filesystem::path> before(before_list.begin(), before_list.end());
  {
    ReleaseOnExit release{*line_};
    line_->set(true);
    std::this_thread::sleep_for(std::chrono::milliseconds(options_.pulse_ms));
  }
  // A camera writing over USB or a network share can pause mid-file, so a new file is complete
  // once its size has not changed for stable_ms and, for a JPEG, it ends with the EOI marker.
  struct Seen {
    uintmax_t size;
    std::chrono::steady_clock::time_point since;
  };
  std::map<std::filesystem::path, Seen> seen;
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::milliseconds(options_.timeout_ms);
  while (std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(options_.poll_ms));
    util::throw_if_stopped();  // Ctrl-C while waiting for the picture
    const auto now = std::chrono::steady_clock::now();
    for (const std::filesystem::path& path : list_images(pickup_folder_)) {
      if (before.count(path)) continue;
      std::error_code ec;
      const uintmax_t size = std::filesystem::file_size(path, ec);
      if (ec || size == 0) continue;
      auto it = seen.find(path);
      if (it == seen.end() || it->second.size != size) {
        seen[path] = Seen{size, now};
        continue;
      }
      if (now - it->second.since < std::chrono::milliseconds(options_.stable_ms)) continue;
      Frame frame;
      frame.encoded = read_file(path);
      if (is_jpeg_name(path) && !ends_with_jpeg_eoi(frame.encoded)) continue;
      frame.extension = path.extension().string();
      frame.metadata["source_file"] = path.string();
      return frame;
    }
  }
  throw CameraError("no new image in " + pickup_folder_.string() + " within " +
                    std::to_string(options_.timeout_ms) + " ms of the shutter pulse on " +
                    line_->describe());
}

}  // namespace camera
