// The error message of a network camera capture that must fail, for the camera tests.
#pragma once

#include <string>

#include "camera/network_camera.h"

namespace simcam_test {

inline std::string capture_error(camera::NetworkCamera& cam) {
  try {
    cam.capture();
  } catch (const camera::CameraError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace simcam_test
