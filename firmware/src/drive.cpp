#include "drive.h"

#include "dcmotor.h"
#include "planner.h"
#include "settings.h"
#include "stepper.h"

namespace drive {
namespace {
constexpr uint8_t kSegmentsPerPass = 4;  // planner work per main loop pass
}

bool is_dc() {
  return settings::config.motor == settings::kDc;
}

bool can_position() {
  return !is_dc() || dcmotor::has_encoder();
}

void init() {
  stepper::init();
  planner::init();
  dcmotor::init();
  stepper::energize(0);
}

bool at_rest() {
  return is_dc() ? dcmotor::at_rest() : !planner::active() && !stepper::running();
}

void move_to(int32_t target) {
  if (is_dc()) {
    dcmotor::move_to(target);
    return;
  }
  stepper::energize(settings::config.run_duty);
  planner::move(target - stepper::position());
}

void spin(int32_t speed) {
  if (is_dc()) {
    dcmotor::spin(speed);
    return;
  }
  stepper::energize(settings::config.run_duty);
  planner::spin(speed);
}

void run_duty(int16_t duty) {
  dcmotor::drive_duty(duty);
}

void stop() {
  if (is_dc()) {
    dcmotor::stop();
  } else {
    planner::stop();
  }
}

void hold(bool on) {
  if (is_dc()) {
    if (!on) dcmotor::release();
  } else {
    stepper::energize(on ? settings::config.hold_duty : 0);
  }
}

void halt() {
  stepper::abort();
  planner::init();
  if (is_dc()) {
    dcmotor::halt();
    dcmotor::release();
  } else {
    stepper::energize(0);
  }
}

bool poll() {
  if (is_dc()) return dcmotor::poll();
  planner::fill(kSegmentsPerPass);
  return true;
}

int32_t position() {
  return is_dc() ? dcmotor::position() : stepper::position();
}

void set_position(int32_t pos) {
  if (is_dc()) {
    dcmotor::set_position(pos);
  } else {
    stepper::set_position(pos);
  }
}

int32_t speed() {
  return is_dc() ? dcmotor::speed() : planner::speed();
}

int32_t uncertainty_mdeg() {
  return is_dc() ? dcmotor::uncertainty_mdeg() : 0;
}

}  // namespace drive
