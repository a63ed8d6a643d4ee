// The machine profile (mechanics/profile/turntable.toml): the turntable's numbers, read once,
// validated, and used by scanhost and by the generator of the firmware's defaults.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace profile {

enum class MotorType { kStepper, kDc };

struct MachineProfile {
  MotorType motor_type = MotorType::kStepper;
  uint16_t steps_per_rev = 200;
  uint8_t step_mode = 2;  // microsteps per full step: 1 full, 2 half
  bool invert_direction = false;
  uint32_t max_speed = 800;      // steps/s
  uint32_t acceleration = 1600;  // steps/s²
  uint8_t run_duty = 255;
  uint8_t hold_duty = 96;
  uint8_t dc_pwm_min = 60;
  uint8_t dc_pwm_max = 255;
  uint32_t encoder_cpr = 0;
  uint16_t gear_motor_teeth = 16;
  uint16_t gear_platter_teeth = 96;
  double gear_backlash_deg = 0.1;  // play at the platter, degrees
  uint32_t settle_ms = 250;
  uint32_t idle_timeout_ms = 60000;
  double platter_diameter_mm = 260;
  double max_object_diameter_mm = 150;
  double max_object_height_mm = 250;
  double camera_distance_mm = 450;
  double camera_height_mm = 120;
  double camera_aim_height_mm = 70;  // the point on the rotation axis the camera looks at
  uint32_t camera_image_width = 1280, camera_image_height = 960;
  double camera_focal_px = 1400;                     // fx = fy, pixels, at the image size above
  std::optional<double> camera_cx_px, camera_cy_px;  // principal point; absent: the centre

  // The principal point: the profile's, or the image centre (width / 2, height / 2, with the
  // top-left pixel's centre at (0.5, 0.5) as in COLMAP).
  double camera_cx() const { return camera_cx_px.value_or(camera_image_width / 2.0); }
  double camera_cy() const { return camera_cy_px.value_or(camera_image_height / 2.0); }

  // Motor steps (in the step mode) for one platter revolution; a whole number only when the gear
  // teeth divide evenly, which validation demands.
  uint32_t steps_per_platter_rev() const;

  // How far a shot's true angle may lie from its commanded one (one sigma, degrees): the drive's
  // resolution at the platter (a rounding: its step over sqrt(12)) and half the gears' backlash.
  // The turntable adjustment's prior on each angle.
  double angle_sigma_deg() const;
};

// Reads and validates a profile; throws std::runtime_error naming the file, key and reason.
MachineProfile load_profile(const std::filesystem::path& path);

// The C header of firmware defaults generated from a profile.
std::string firmware_defaults_header(const MachineProfile& profile, const std::string& source_name);

}  // namespace profile
