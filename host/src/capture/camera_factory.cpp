#include "capture/camera_factory.h"

#include "camera/folder_camera.h"
#include "camera/gpio_shutter_camera.h"
#include "camera/network_camera.h"
#include "camera/opencv_camera.h"
#include "camera/tethered_camera.h"

namespace capture {

std::unique_ptr<camera::Camera> open_camera(const config::CameraConfig& c) {
  if (c.backend == "folder") return std::make_unique<camera::FolderCamera>(c.folder);
  if (c.backend == "opencv") return std::make_unique<camera::OpenCvCamera>(c.source);
  if (c.backend == "gphoto2") {
    return std::make_unique<camera::TetheredCamera>(camera::make_gphoto2_tether(c.keep_on_card));
  }
  if (c.backend == "gpio") {
    camera::ShutterOptions options;
    options.pulse_ms = c.pulse_ms;
    options.timeout_ms = c.timeout_ms;
    return std::make_unique<camera::GpioShutterCamera>(
        camera::open_gpiod_line(c.gpio_chip, static_cast<unsigned>(c.gpio_line), c.active_low),
        c.folder, options);
  }
  if (c.backend == "network") {
    camera::NetworkCameraOptions options = camera::parse_camera_address(c.address);
    options.capture_timeout_ms = static_cast<uint32_t>(c.timeout_ms);
    options.token = c.token;
    return std::make_unique<camera::NetworkCamera>(options);
  }
  throw camera::CameraError("unknown camera backend \"" + c.backend + "\"");
}

}  // namespace capture
