#include "camera/opencv_camera.h"

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

namespace camera {
namespace {

bool is_device_index(const std::string& source) {
  return !source.empty() && source.size() < 4 &&
         source.find_first_not_of("0123456789") == std::string::npos;
}

}  // namespace

bool is_live_source(const std::string& source) {
  return is_device_index(source) || source.rfind("/dev/", 0) == 0 ||
         source.find("://") != std::string::npos;
}

OpenCvCamera::OpenCvCamera(const std::string& source, OpenCvCameraOptions options)
    : source_(source), options_(options), capture_(std::make_unique<cv::VideoCapture>()) {
  // A missing file is said plainly, before VideoCapture probes every backend for it (its
  // libgphoto2 backend would scan the USB bus for a camera of that name).
  const bool is_file = !is_live_source(source) && source.find('%') == std::string::npos;
  if (is_file && !std::filesystem::exists(source)) {
    throw CameraError("OpenCV camera source '" + source + "': no such file");
  }
  const bool opened = is_device_index(source) ? capture_->open(std::stoi(source), cv::CAP_V4L2)
                                              : capture_->open(source);
  if (!opened || !capture_->isOpened())
    throw CameraError("OpenCV cannot open camera source '" + source + "'");
  if (options_.flush_frames < 0) options_.flush_frames = is_live_source(source) ? 4 : 0;
  if (is_live_source(source)) capture_->set(cv::CAP_PROP_BUFFERSIZE, 1);
  if (options_.width > 0) capture_->set(cv::CAP_PROP_FRAME_WIDTH, options_.width);
  if (options_.height > 0) capture_->set(cv::CAP_PROP_FRAME_HEIGHT, options_.height);
}

OpenCvCamera::~OpenCvCamera() = default;

std::string OpenCvCamera::describe() const {
  return "opencv " + source_ + " (" + capture_->getBackendName() + ")";
}

Frame OpenCvCamera::capture() {
  for (int i = 0; i < options_.flush_frames; ++i) {
    if (!capture_->grab())
      throw CameraError("camera source '" + source_ + "' stopped delivering frames");
  }
  cv::Mat image;
  if (!capture_->read(image) || image.empty()) {
    throw CameraError("camera source '" + source_ + "' delivered no frame");
  }
  Frame frame;
  if (!cv::imencode(".jpg", image, frame.encoded,
                    {cv::IMWRITE_JPEG_QUALITY, options_.jpeg_quality})) {
    throw CameraError("cannot encode the frame from '" + source_ + "' as JPEG");
  }
  frame.metadata["width"] = std::to_string(image.cols);
  frame.metadata["height"] = std::to_string(image.rows);
  frame.metadata["source"] = source_;
  return frame;
}

}  // namespace camera
