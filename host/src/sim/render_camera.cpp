#include "sim/render_camera.h"

#include <chrono>
#include <cmath>
#include <thread>

#include "sim/capture_truth.h"

namespace sim {

PinholeCamera make_camera(const profile::MachineProfile& profile, const CameraSettings& s) {
  const double w0 = profile.camera_image_width, h0 = profile.camera_image_height;
  PinholeCamera c;
  c.width = s.width > 0 ? s.width : s.height > 0 ? int(std::lround(s.height * w0 / h0)) : int(w0);
  c.height = s.height > 0 ? s.height : int(std::lround(c.width * h0 / w0));
  c.fx = c.fy = (s.focal_px > 0 ? s.focal_px : profile.camera_focal_px) * c.width / w0;
  c.cx = profile.camera_cx() * c.width / w0;
  c.cy = profile.camera_cy() * c.height / h0;
  c.world_from_camera = turntable_camera_pose(profile.camera_distance_mm, profile.camera_height_mm,
                                              profile.camera_aim_height_mm);
  return c;
}

VirtualCamera::VirtualCamera(Scene scene, PinholeCamera camera, CameraSettings settings,
                             const PlatterClock& clock)
    : scene_(std::move(scene)), camera_(camera), settings_(settings), clock_(clock) {}

Frame VirtualCamera::expose_now() {
  std::lock_guard<std::mutex> lock(mutex_);
  const double trigger = clock_.now_s();
  const double end = exposure_end_s(trigger, settings_.exposure);
  // The platter's angle is known only up to now: wait for the end of the exposure.
  while (clock_.now_s() < end) {
    const double wall_s = (end - clock_.now_s()) / std::max(1e-6, clock_.speedup());
    std::this_thread::sleep_for(std::chrono::duration<double>(std::max(wall_s, 1e-4)));
  }
  return expose(scene_, camera_, clock_, trigger, settings_.exposure, 0x5EED0000u + shots_++);
}

CaptureResult VirtualCamera::capture() {
  const Frame frame = expose_now();
  CaptureResult r;
  r.jpeg = encode_jpeg(frame.image, settings_.jpeg_quality);
  r.width = frame.image.cols;
  r.height = frame.image.rows;
  r.metadata = {{"camera", "scanhost virtual camera"},
                {"platter_angle_deg", frame.exposure.angle_mid_deg},
                {"exposure_s", settings_.exposure.exposure_s},
                {"latency_s", settings_.exposure.latency_s},
                {"groundtruth", ground_truth_json(camera_, frame.exposure)},
                {"mask_png_base64", encode_mask_base64(frame.object_mask)}};
  return r;
}

}  // namespace sim
