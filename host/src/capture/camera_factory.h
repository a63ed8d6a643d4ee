// The camera that `--camera` names, built from the scan configuration's [camera] table.
#pragma once

#include <memory>

#include "camera/camera.h"
#include "config/scan_config.h"

namespace capture {

// Opens the backend; throws camera::CameraError naming it and why it cannot.
std::unique_ptr<camera::Camera> open_camera(const config::CameraConfig& config);

}  // namespace capture
