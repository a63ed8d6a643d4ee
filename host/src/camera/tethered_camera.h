// A tethered camera (DSLR, mirrorless) through libgphoto2, its USB connection kept open between
// shots, retried while the camera reports busy and reopened once after an I/O error.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "camera/camera.h"

namespace camera {

// A libgphoto2 call failed; `code` is its GP_ERROR_* value.
class TetherError : public CameraError {
 public:
  TetherError(int code, const std::string& what) : CameraError(what), code_(code) {}
  int code() const { return code_; }
  bool busy() const;  // the camera is still busy with the previous shot
  bool io() const;    // the USB link failed: reconnecting may help

 private:
  int code_;
};

// The libgphoto2 calls the camera needs, behind an interface so that its logic is tested without
// a camera; make_gphoto2_tether() gives the real one.
class Tether {
 public:
  virtual ~Tether() = default;
  virtual void connect() = 0;
  virtual void disconnect() = 0;
  virtual std::string model() = 0;
  // Takes a picture and downloads it; sets *file_name to the camera's name for it.
  virtual std::vector<uint8_t> capture(std::string* file_name) = 0;
};

// The first camera libgphoto2 autodetects; keep_on_card leaves each shot on the memory card too.
std::unique_ptr<Tether> make_gphoto2_tether(bool keep_on_card);

struct TetherOptions {
  int busy_retries = 10;
  int busy_wait_ms = 200;
};

class TetheredCamera : public Camera {
 public:
  explicit TetheredCamera(std::unique_ptr<Tether> tether, TetherOptions options = {});
  ~TetheredCamera() override;

  std::string describe() const override;
  Frame capture() override;

 private:
  void ensure_connected();

  std::unique_ptr<Tether> tether_;
  TetherOptions options_;
  bool connected_ = false;
  std::string model_;
};

}  // namespace camera
