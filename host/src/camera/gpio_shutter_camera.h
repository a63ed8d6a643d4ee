// A camera fired through a GPIO line (an optocoupler on its remote-shutter jack), its images
// picked up from the folder the camera writes to (a card reader, an FTP drop, a sync folder).
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "camera/camera.h"

namespace camera {

// One output line; the real one is libgpiod's, tests use their own.
class OutputLine {
 public:
  virtual ~OutputLine() = default;
  virtual void set(bool active) = 0;
  virtual std::string describe() const = 0;
};

// Requests `offset` on `chip` ("gpiochip0", "/dev/gpiochip0" or a label) as an output, inactive.
// Throws CameraError naming the chip and line.
std::unique_ptr<OutputLine> open_gpiod_line(const std::string& chip, unsigned offset,
                                            bool active_low);

struct ShutterOptions {
  int pulse_ms = 100;      // how long the shutter line stays active
  int timeout_ms = 15000;  // from the pulse to a complete new image in the pickup folder
  int poll_ms = 50;
  int stable_ms = 500;  // a new file's size must hold this long before it is taken
};

class GpioShutterCamera : public Camera {
 public:
  GpioShutterCamera(std::unique_ptr<OutputLine> line, std::filesystem::path pickup_folder,
                    ShutterOptions options = {});

  std::string describe() const override;
  // Pulses the line, then waits for a new image file whose size has stopped changing.
  Frame capture() override;

 private:
  std::unique_ptr<OutputLine> line_;
  std::filesystem::path pickup_folder_;
  ShutterOptions options_;
};

}  // namespace camera
