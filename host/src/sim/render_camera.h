// The virtual camera as a whole: the scene, the camera's intrinsics and pose, exposure settings
// and the platter's true motion; each trigger renders, encodes a JPEG and gives the capture's
// ground truth, ready for the camera server (sim/camera_server.h).
#pragma once

#include <memory>
#include <mutex>

#include "profile/machine_profile.h"
#include "sim/camera_server.h"
#include "sim/render.h"
#include "sim/render_exposure.h"
#include "sim/scene.h"
#include "sim/scene_motion.h"

namespace sim {

// Overrides of the machine profile's [camera] section (command-line flags) and the settings the
// profile does not hold.
struct CameraSettings {
  int width = 0, height = 0;  // 0: the profile's image size; one alone keeps the aspect ratio
  double focal_px = 0;        // 0: the profile's focal_px; either is at the profile's image size
  int jpeg_quality = 92;
  ExposureSettings exposure;
};

// The pinhole camera of the profile's [camera] section: its pose (distance from the axis,
// height, aim point) and intrinsics; an image size other than the profile's scales the focal
// length with the width and the principal point with each side.
PinholeCamera make_camera(const profile::MachineProfile& profile, const CameraSettings& settings);

class VirtualCamera {
 public:
  // The clock must outlive the camera.
  VirtualCamera(Scene scene, PinholeCamera camera, CameraSettings settings,
                const PlatterClock& clock);

  // Triggers now (the clock's time), waits in wall time until the exposure has ended, and
  // renders it. Safe to call from the server's threads (one capture at a time).
  Frame expose_now();
  // expose_now() as the camera server's reply: JPEG, size and metadata with the ground-truth
  // record ("groundtruth", JSON) and the object mask ("mask_png_base64"); see docs/simulator.md.
  CaptureResult capture();

  const Scene& scene() const { return scene_; }
  const PinholeCamera& camera() const { return camera_; }

 private:
  Scene scene_;
  PinholeCamera camera_;
  CameraSettings settings_;
  const PlatterClock& clock_;
  std::mutex mutex_;
  uint64_t shots_ = 0;
};

}  // namespace sim
