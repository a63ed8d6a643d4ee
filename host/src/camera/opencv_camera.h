// A camera read through OpenCV's VideoCapture: a V4L2 webcam ("0", "/dev/video0"), an IP-camera
// stream URL (a phone running an IP-camera app), a video file or an image sequence ("f_%03d.png").
#pragma once

#include <memory>
#include <string>

#include "camera/camera.h"

namespace cv {
class VideoCapture;
}

namespace camera {

struct OpenCvCameraOptions {
  int width = 0;  // requested frame size; 0 keeps the source's
  int height = 0;
  int jpeg_quality = 95;
  // Frames grabbed and dropped before the one returned: live sources buffer a few frames, and
  // one taken before the platter settled must never be returned. -1: 4 for live sources, 0 for
  // files.
  int flush_frames = -1;
};

class OpenCvCamera : public Camera {
 public:
  // Opens the source; throws CameraError naming it when OpenCV cannot.
  explicit OpenCvCamera(const std::string& source, OpenCvCameraOptions options = {});
  ~OpenCvCamera() override;

  std::string describe() const override;
  Frame capture() override;

 private:
  std::string source_;
  OpenCvCameraOptions options_;
  std::unique_ptr<cv::VideoCapture> capture_;
};

// True when `source` names a live device or stream rather than a file.
bool is_live_source(const std::string& source);

}  // namespace camera
