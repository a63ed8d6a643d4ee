// One interface for every camera the scanner can trigger: network camera (phone app or the
// simulator), OpenCV VideoCapture (V4L2 webcam, IP stream, video file), libgphoto2 tethered
// camera, GPIO shutter line with folder pickup, and a folder importer.
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace camera {

// A capture failed: the camera did not answer, refused, or delivered something unusable.
class CameraError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Frame {
  // The image file exactly as the camera delivered it (usually JPEG): stored as is, never
  // re-encoded, so nothing of what was captured is lost.
  std::vector<uint8_t> encoded;
  std::string extension = ".jpg";               // file name extension matching `encoded`
  std::map<std::string, std::string> metadata;  // what the camera reported (exposure, angle, ...)
};

class Camera {
 public:
  virtual ~Camera() = default;
  // A short description for logs and the scan journal, e.g. "gphoto2 Canon EOS 600D".
  virtual std::string describe() const = 0;
  // Triggers one exposure now and returns its image. Throws CameraError.
  virtual Frame capture() = 0;
};

}  // namespace camera
