#include "profile/machine_profile.h"

#include <cmath>

#include <toml++/toml.h>

#include <sstream>
#include <stdexcept>

namespace profile {
namespace {

// Reads one value with its bounds; a key that is absent keeps the default, one that is present
// with the wrong type or out of range is an error (never clamped).
class Reader {
 public:
  Reader(const toml::table& root, const std::filesystem::path& path) : root_(root), path_(path) {}

  template <typename T>
  void integer(const char* section, const char* key, T* out, int64_t min, int64_t max) {
    const toml::node* node = find(section, key);
    if (node == nullptr) return;
    const auto value = node->value<int64_t>();
    if (!value || node->is_floating_point()) fail(section, key, "must be an integer");
    if (*value < min || *value > max) {
      fail(section, key, "must be in " + std::to_string(min) + ".." + std::to_string(max));
    }
    *out = static_cast<T>(*value);
  }

  void real(const char* section, const char* key, double* out, double min, double max) {
    const toml::node* node = find(section, key);
    if (node == nullptr) return;
    const auto value = node->value<double>();
    if (!value) fail(section, key, "must be a number");
    if (*value < min || *value > max) fail(section, key, "is out of range");
    *out = *value;
  }

  void real(const char* section, const char* key, std::optional<double>* out, double min,
            double max) {
    double value = 0;
    if (find(section, key) == nullptr) return;
    real(section, key, &value, min, max);
    *out = value;
  }

  void boolean(const char* section, const char* key, bool* out) {
    const toml::node* node = find(section, key);
    if (node == nullptr) return;
    if (!node->is_boolean()) fail(section, key, "must be true or false");
    *out = *node->value<bool>();
  }

  // A string that must be one of `choices`; returns its index, or -1 when absent.
  int choice(const char* section, const char* key, std::initializer_list<const char*> choices) {
    const toml::node* node = find(section, key);
    if (node == nullptr) return -1;
    const auto value = node->value<std::string>();
    int index = 0;
    std::string list;
    for (const char* c : choices) {
      if (value && *value == c) return index;
      list += (index++ ? ", " : "") + std::string("\"") + c + "\"";
    }
    fail(section, key, "must be one of " + list);
  }

  [[noreturn]] void fail(const char* section, const char* key, const std::string& why) const {
    throw std::runtime_error(path_.string() + ": [" + section + "] " + key + " " + why);
  }

 private:
  const toml::node* find(const char* section, const char* key) const {
    const toml::table* table = root_[section].as_table();
    return table ? table->get(key) : nullptr;
  }

  const toml::table& root_;
  const std::filesystem::path& path_;
};

}  // namespace

uint32_t MachineProfile::steps_per_platter_rev() const {
  return static_cast<uint32_t>(uint64_t{steps_per_rev} * step_mode * gear_platter_teeth /
                               gear_motor_teeth);
}

double MachineProfile::angle_sigma_deg() const {
  // A DC motor is placed by its encoder, or without one by the pot's 10-bit reading of a turn.
  const double counts_per_rev = motor_type == MotorType::kStepper ? steps_per_platter_rev()
                                : encoder_cpr > 0
                                    ? double(encoder_cpr) * gear_platter_teeth / gear_motor_teeth
                                    : 1024.0;
  const double resolution = 360.0 / counts_per_rev;
  return std::sqrt(resolution * resolution / 12 + gear_backlash_deg * gear_backlash_deg / 4);
}

MachineProfile load_profile(const std::filesystem::path& path) {
  toml::table root;
  try {
    root = toml::parse_file(path.string());
  } catch (const toml::parse_error& e) {
    std::ostringstream what;
    what << path.string() << ":" << e.source().begin.line << ": " << e.description();
    throw std::runtime_error(what.str());
  }
  MachineProfile p;
  Reader r(root, path);
  if (const int type = r.choice("motor", "type", {"stepper", "dc"}); type >= 0) {
    p.motor_type = type == 0 ? MotorType::kStepper : MotorType::kDc;
  }
  r.integer("motor", "steps_per_rev", &p.steps_per_rev, 4, 10000);
  if (const int mode = r.choice("motor", "step_mode", {"full", "half"}); mode >= 0) {
    p.step_mode = static_cast<uint8_t>(mode + 1);
  }
  r.boolean("motor", "invert_direction", &p.invert_direction);
  r.integer("motor", "max_speed", &p.max_speed, 1, 30000);
  r.integer("motor", "acceleration", &p.acceleration, 1, 1000000);
  r.integer("motor", "run_duty", &p.run_duty, 0, 255);
  r.integer("motor", "hold_duty", &p.hold_duty, 0, 255);
  r.integer("dc", "pwm_min", &p.dc_pwm_min, 0, 255);
  r.integer("dc", "pwm_max", &p.dc_pwm_max, 1, 255);
  r.integer("dc", "encoder_cpr", &p.encoder_cpr, 0, 1000000);
  r.integer("gear", "motor_teeth", &p.gear_motor_teeth, 1, 1000);
  r.integer("gear", "platter_teeth", &p.gear_platter_teeth, 1, 10000);
  r.real("gear", "backlash_deg", &p.gear_backlash_deg, 0, 10);
  r.integer("timing", "settle_ms", &p.settle_ms, 0, 10000);
  r.integer("timing", "idle_timeout_ms", &p.idle_timeout_ms, 0, 3600000);
  r.real("platter", "diameter_mm", &p.platter_diameter_mm, 50, 2000);
  r.real("platter", "max_object_diameter_mm", &p.max_object_diameter_mm, 1, 2000);
  r.real("platter", "max_object_height_mm", &p.max_object_height_mm, 1, 2000);
  r.real("camera", "distance_mm", &p.camera_distance_mm, 50, 10000);
  r.real("camera", "height_mm", &p.camera_height_mm, -1000, 10000);
  r.real("camera", "aim_height_mm", &p.camera_aim_height_mm, -1000, 10000);
  r.integer("camera", "image_width", &p.camera_image_width, 64, 16384);
  r.integer("camera", "image_height", &p.camera_image_height, 48, 16384);
  r.real("camera", "focal_px", &p.camera_focal_px, 1, 1e6);
  r.real("camera", "cx_px", &p.camera_cx_px, 0, 16384);
  r.real("camera", "cy_px", &p.camera_cy_px, 0, 16384);

  if (p.dc_pwm_min > p.dc_pwm_max) r.fail("dc", "pwm_min", "must not exceed pwm_max");
  if (uint64_t{p.steps_per_rev} * p.step_mode * p.gear_platter_teeth % p.gear_motor_teeth != 0) {
    r.fail("gear", "motor_teeth",
           "must divide steps_per_rev x step_mode x platter_teeth: a platter "
           "revolution must be a whole number of steps, or positions drift");
  }
  if (p.camera_cx() > p.camera_image_width)
    r.fail("camera", "cx_px", "must lie inside image_width");
  if (p.camera_cy() > p.camera_image_height)
    r.fail("camera", "cy_px", "must lie inside image_height");
  if (p.max_object_diameter_mm > p.platter_diameter_mm) {
    r.fail("platter", "max_object_diameter_mm", "must not exceed diameter_mm");
  }
  return p;
}

std::string firmware_defaults_header(const MachineProfile& p, const std::string& source_name) {
  std::ostringstream h;
  h << "// Generated from " << source_name << " by make-machine-defaults: do not edit.\n"
    << "#pragma once\n\n"
    << "#define MACHINE_MOTOR_TYPE " << (p.motor_type == MotorType::kStepper ? 0 : 1)
    << "  // 0 stepper, 1 DC gear motor\n"
    << "#define MACHINE_STEPS_PER_REV " << p.steps_per_rev << '\n'
    << "#define MACHINE_STEP_MODE " << int{p.step_mode} << "  // 1 full step, 2 half step\n"
    << "#define MACHINE_INVERT_DIRECTION " << (p.invert_direction ? 1 : 0) << '\n'
    << "#define MACHINE_MAX_SPEED " << p.max_speed << "UL  // steps/s\n"
    << "#define MACHINE_ACCELERATION " << p.acceleration << "UL  // steps/s^2\n"
    << "#define MACHINE_RUN_DUTY " << int{p.run_duty} << '\n'
    << "#define MACHINE_HOLD_DUTY " << int{p.hold_duty} << '\n'
    << "#define MACHINE_DC_PWM_MIN " << int{p.dc_pwm_min} << '\n'
    << "#define MACHINE_DC_PWM_MAX " << int{p.dc_pwm_max} << '\n'
    << "#define MACHINE_ENCODER_CPR " << p.encoder_cpr << "UL  // per gear-motor output turn\n"
    << "#define MACHINE_GEAR_MOTOR_TEETH " << p.gear_motor_teeth << '\n'
    << "#define MACHINE_GEAR_PLATTER_TEETH " << p.gear_platter_teeth << '\n'
    << "#define MACHINE_SETTLE_MS " << p.settle_ms << "UL\n"
    << "#define MACHINE_IDLE_TIMEOUT_MS " << p.idle_timeout_ms << "UL\n";
  return h.str();
}

}  // namespace profile
