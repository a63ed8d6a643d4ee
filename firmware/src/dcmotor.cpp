#include "dcmotor.h"

#include <math.h>

#include "hal.h"
#include "settings.h"

namespace dcmotor {
namespace {

constexpr uint16_t kRestMs = 100;         // braked and still this long: at rest
constexpr int32_t kUnknownMdeg = 180000;  // uncertainty before two index pulses were seen
constexpr uint8_t kForward = 0x1, kReverse = 0x2, kBrake = 0x3;  // IN1/IN2 bits

enum class Mode : uint8_t { kOff, kBraked, kSpin, kMove, kDuty };

Mode mode;
int32_t target_speed;  // units/s
int32_t ramp_speed;    // commanded after the acceleration limit
int32_t target_pos;
int16_t fixed_duty;
int32_t offset;  // position() - encoder counts
int32_t last_count;
int32_t measured;  // units/s over the last period
int32_t integral;  // counts of speed error accumulated (error x seconds)
uint32_t last_poll;
uint32_t still_since;  // last time the encoder moved (or the brake went on)
// Index-pulse angle estimate (no encoder): base angle at the last pulse, pulse period.
bool index_was_active;
uint8_t index_pulses;
uint32_t last_index;
uint32_t period, prev_period;
int32_t base_mdeg;
int8_t drive_dir;

const settings::Config& cfg() {
  return settings::config;
}

int32_t encoder() {
  const int32_t c = hal::encoder_count();
  return cfg().invert ? -c : c;
}

// Drives bridge A at signed duty (positive: forward), honouring the direction setting.
void output(int16_t duty) {
  if (duty == 0) {
    hal::set_bridge_inputs(kBrake);
    hal::set_enable_duty(255, 0);
    return;
  }
  const bool forward = (duty > 0) != (cfg().invert != 0);
  drive_dir = duty > 0 ? 1 : -1;
  hal::set_bridge_inputs(forward ? kForward : kReverse);
  hal::set_enable_duty(static_cast<uint8_t>(duty > 0 ? duty : -duty), 0);
}

void brake() {
  mode = Mode::kBraked;
  ramp_speed = target_speed = 0;
  integral = 0;
  still_since = hal::millis();
  output(0);
}

// Open-loop duty for a speed: linear from pwm_min to pwm_max at max_speed.
int32_t feed_forward(int32_t v) {
  if (v == 0) return 0;
  const int32_t mag = v > 0 ? v : -v;
  const int32_t duty =
      cfg().pwm_min + (cfg().pwm_max - cfg().pwm_min) * static_cast<int64_t>(mag) / cfg().max_speed;
  return v > 0 ? duty : -duty;
}

int32_t clamp(int32_t v, int32_t lo, int32_t hi) {
  return v < lo ? lo : (v > hi ? hi : v);
}

// Moves ramp_speed towards `want`, by at most one period's acceleration.
void ramp_to(int32_t want) {
  const int32_t step = clamp(cfg().accel / (1000 / kPeriodMs), 1, 1000000);
  ramp_speed = clamp(want, ramp_speed - step, ramp_speed + step);
}

// One period of the PI speed loop around ramp_speed.
int16_t speed_loop() {
  const int32_t error = ramp_speed - measured;
  const int32_t wind = cfg().ki ? 255L * 256 * 1000 / kPeriodMs / cfg().ki : 0;
  integral = clamp(integral + error, -wind, wind);  // error x periods
  const int64_t pi = (static_cast<int64_t>(cfg().kp) * error +
                      static_cast<int64_t>(cfg().ki) * integral * kPeriodMs / 1000) /
                     256;
  return static_cast<int16_t>(
      clamp(feed_forward(ramp_speed) + static_cast<int32_t>(pi), -cfg().pwm_max, cfg().pwm_max));
}

// Watches the index input; the estimate snaps to whole turns at each pulse.
void poll_index(uint32_t now) {
  const bool active = hal::home_active();
  if (active && !index_was_active) {
    const int32_t turns = (position() + 180000 * drive_dir) / 360000;  // nearest whole turn
    if (index_pulses > 0) {
      prev_period = period;
      period = now - last_index;
    }
    if (index_pulses < 2) ++index_pulses;
    last_index = now;
    base_mdeg = turns * 360000;
  }
  index_was_active = active;
}

void control(uint32_t now) {
  const int32_t count = encoder();
  measured = (count - last_count) * static_cast<int32_t>(1000 / kPeriodMs);
  if (count != last_count) still_since = now;
  last_count = count;
  switch (mode) {
    case Mode::kSpin:
      ramp_to(target_speed);
      output(has_encoder() ? speed_loop() : static_cast<int16_t>(feed_forward(ramp_speed)));
      if (target_speed == 0 && ramp_speed == 0) brake();
      break;
    case Mode::kMove: {
      const int32_t left = target_pos - position();
      if (left <= kPositionTolerance && left >= -kPositionTolerance) {
        brake();
        break;
      }
      // The speed from which the acceleration can still stop at the target.
      const float reach = sqrtf(2.0f * cfg().accel * static_cast<float>(left > 0 ? left : -left));
      const int32_t cap = reach < cfg().max_speed ? static_cast<int32_t>(reach) : cfg().max_speed;
      const int32_t want = left > 0 ? cap : -cap;
      ramp_to(want);
      if ((want >= 0) == (ramp_speed >= 0) &&
          (ramp_speed > 0 ? ramp_speed > want : ramp_speed < want)) {
        ramp_speed = want;  // braking follows the stopping curve at once
      }
      output(speed_loop());
      break;
    }
    case Mode::kDuty:
      output(fixed_duty);
      break;
    case Mode::kOff:
    case Mode::kBraked:
      break;
  }
}

}  // namespace

void init() {
  mode = Mode::kOff;
  target_speed = ramp_speed = measured = integral = 0;
  last_count = encoder();
  offset = -last_count;
  last_poll = still_since = hal::millis();
  index_was_active = hal::home_active();
  index_pulses = 0;
  period = prev_period = 0;
  base_mdeg = 0;
  drive_dir = 1;
}

bool has_encoder() {
  return cfg().encoder_cpr > 0;
}

void move_to(int32_t target) {
  target_pos = target;
  mode = Mode::kMove;
  still_since = hal::millis();
}

void spin(int32_t speed) {
  if (mode != Mode::kSpin) ramp_speed = has_encoder() ? measured : 0;
  target_speed = speed;
  mode = Mode::kSpin;
  still_since = hal::millis();
}

void drive_duty(int16_t duty) {
  mode = Mode::kDuty;
  fixed_duty = duty;
  output(duty);
}

void stop() {
  if (mode == Mode::kMove || mode == Mode::kSpin) {
    if (mode == Mode::kMove) ramp_speed = measured;
    mode = Mode::kSpin;
    target_speed = 0;
  } else if (mode == Mode::kDuty) {
    brake();
  }
}

void halt() {
  brake();
}

void release() {
  mode = Mode::kOff;
  hal::set_bridge_inputs(0);
  hal::set_enable_duty(0, 0);
}

bool at_rest() {
  if (mode != Mode::kBraked && mode != Mode::kOff) return false;
  return hal::millis() - still_since >= kRestMs;
}

bool poll() {
  const uint32_t now = hal::millis();
  if (!has_encoder()) poll_index(now);
  if (now - last_poll < kPeriodMs) return true;
  last_poll = now;
  control(now);
  if (!has_encoder()) return true;
  const bool driven = mode == Mode::kSpin || mode == Mode::kMove || mode == Mode::kDuty;
  return !(driven && now - still_since > kStallMs);
}

int32_t position() {
  if (has_encoder()) return encoder() + offset;
  if (index_pulses < 2 || period == 0) return base_mdeg;
  const uint32_t since = hal::millis() - last_index;
  const uint32_t elapsed = since < period ? since : period;
  return base_mdeg + drive_dir * static_cast<int32_t>(360000LL * elapsed / period);
}

void set_position(int32_t pos) {
  if (has_encoder()) {
    offset = pos - encoder();
  } else {
    base_mdeg = pos;
    last_index = hal::millis();
  }
}

int32_t speed() {
  if (has_encoder()) return measured;
  if (index_pulses < 2 || period == 0 || mode == Mode::kBraked || mode == Mode::kOff) return 0;
  return drive_dir * static_cast<int32_t>(360000000LL / period);
}

int32_t uncertainty_mdeg() {
  if (has_encoder()) return 0;
  if (index_pulses < 2 || period == 0) return kUnknownMdeg;
  // The speed may change as much as it did between the last two turns, over the time since the
  // last pulse; plus one control period of timing.
  const uint32_t since = hal::millis() - last_index;
  const uint32_t change = period > prev_period ? period - prev_period : prev_period - period;
  const int64_t drift = 360000LL * change * since / (static_cast<int64_t>(period) * period);
  const int64_t total = drift + 360000LL * kPeriodMs / period;
  return static_cast<int32_t>(total < kUnknownMdeg ? total : kUnknownMdeg);
}

}  // namespace dcmotor
