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

// Camera settings the machine profile does not hold.
struct CameraSettings {
  int width = 1280, height = 960;
  double focal_px = 1400;         // at 1280 pixels wide; scaled with the width
  double look_at_height_mm = 70;  // the point on the axis the camera aims at
  int jpeg_quality = 92;
  ExposureSettings exposure;
};

// The pinhole camera of the profile's [camera] section (distance from the axis, height above
// the platter) with the settings' resolution and focal length; principal point at the centre.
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
  // record ("groundtruth", JSON) and the object mask ("mask_png_base64"); see README.md.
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
