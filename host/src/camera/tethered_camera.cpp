#include "camera/tethered_camera.h"

#include <gphoto2/gphoto2.h>

#include <chrono>
#include <cstring>
#include <thread>

#include "util/stop_signal.h"

namespace camera {
namespace {

void check(int rc, const char* what) {
  if (rc < GP_OK)
    throw TetherError(rc, std::string("gphoto2: ") + what + ": " + gp_result_as_string(rc));
}

class Gphoto2Tether : public Tether {
 public:
  explicit Gphoto2Tether(bool keep_on_card)
      : keep_on_card_(keep_on_card), context_(gp_context_new()) {}
  ~Gphoto2Tether() override {
    disconnect();
    gp_context_unref(context_);
  }

  void connect() override {
    disconnect();
    check(gp_camera_new(&camera_), "cannot create a camera");
    const int rc = gp_camera_init(camera_, context_);
    if (rc < GP_OK) {
      gp_camera_free(camera_);
      camera_ = nullptr;
      check(rc,
            "no tethered camera found (is it on, in PTP mode, and not mounted by the desktop?)");
    }
  }

  void disconnect() override {
    if (camera_ == nullptr) return;
    gp_camera_exit(camera_, context_);
    gp_camera_free(camera_);
    camera_ = nullptr;
  }

  std::string model() override {
    CameraAbilities abilities;
    check(gp_camera_get_abilities(camera_, &abilities), "cannot read the camera model");
    return abilities.model;
  }

  std::vector<uint8_t> capture(std::string* file_name) override {
    CameraFilePath path;
    std::memset(&path, 0, sizeof path);
    check(gp_camera_capture(camera_, GP_CAPTURE_IMAGE, &path, context_), "capture failed");
    CameraFile* file = nullptr;
    check(gp_file_new(&file), "cannot allocate a file");
    const int rc =
        gp_camera_file_get(camera_, path.folder, path.name, GP_FILE_TYPE_NORMAL, file, context_);
    std::vector<uint8_t> bytes;
    if (rc >= GP_OK) {
      const char* data = nullptr;
      unsigned long size = 0;
      if (gp_file_get_data_and_size(file, &data, &size) >= GP_OK) bytes.assign(data, data + size);
    }
    gp_file_free(file);
    check(rc, "cannot download the picture");
    if (!keep_on_card_) gp_camera_file_delete(camera_, path.folder, path.name, context_);
    *file_name = path.name;
    return bytes;
  }

 private:
  bool keep_on_card_;
  GPContext* context_;
  ::Camera* camera_ = nullptr;
};

}  // namespace

bool TetherError::busy() const {
  return code_ == GP_ERROR_CAMERA_BUSY;
}

bool TetherError::io() const {
  return code_ == GP_ERROR_IO || code_ == GP_ERROR_TIMEOUT ||
         (code_ <= GP_ERROR_IO_INIT && code_ >= GP_ERROR_IO_USB_CLAIM);
}

std::unique_ptr<Tether> make_gphoto2_tether(bool keep_on_card) {
  return std::make_unique<Gphoto2Tether>(keep_on_card);
}

TetheredCamera::TetheredCamera(std::unique_ptr<Tether> tether, TetherOptions options)
    : tether_(std::move(tether)), options_(options) {}

TetheredCamera::~TetheredCamera() {
  if (connected_) tether_->disconnect();
}

void TetheredCamera::ensure_connected() {
  if (connected_) return;
  tether_->connect();
  connected_ = true;
  model_ = tether_->model();
}

std::string TetheredCamera::describe() const {
  return "gphoto2 " + (model_.empty() ? "camera" : model_);
}

Frame TetheredCamera::capture() {
  bool reconnected = false;
  int busy = 0;
  for (;;) {
    try {
      ensure_connected();
      Frame frame;
      std::string name;
      frame.encoded = tether_->capture(&name);
      if (frame.encoded.empty()) throw CameraError("gphoto2: the camera delivered an empty file");
      const size_t dot = name.rfind('.');
      if (dot != std::string::npos) frame.extension = name.substr(dot);
      frame.metadata["camera_file"] = name;
      frame.metadata["model"] = model_;
      return frame;
    } catch (const TetherError& e) {
      if (e.busy() && busy < options_.busy_retries) {
        ++busy;
        std::this_thread::sleep_for(std::chrono::milliseconds(options_.busy_wait_ms));
        util::throw_if_stopped();
        continue;
      }
      if (e.io() && !reconnected) {
        reconnected = true;
        tether_->disconnect();
        connected_ = false;
        continue;
      }
      throw;
    }
  }
}

}  // namespace camera
