#include "machine.h"

#include "drive.h"
#include "hal.h"
#include "homing.h"
#include "report.h"
#include "safety.h"
#include "settings.h"

namespace machine {
namespace {

using proto::State;

constexpr uint16_t kManualPeriodMs = 50;
constexpr uint16_t kPotDeadband = 8;  // pot readings below this stop the motor

State current = State::kIdle;
State held_from = State::kIdle;  // what a feed hold interrupted
bool resume_pending;
bool motion_has_seq;
uint16_t motion_seq;
bool cancelled;  // STOP: the motion's @done says `stopped`
int32_t target_units;
int32_t target_angle;  // milli-degrees
int32_t spin_speed;
bool energized;
bool is_homed;
uint32_t since;        // settle start, or last activity for the idle timeout
uint32_t last_report;  // last @pos
uint32_t last_manual;

void energize_run() {
  energized = true;
}

void start_move(int32_t target) {
  energize_run();
  drive::move_to(target);
}

void start_spin(int32_t v) {
  energize_run();
  drive::spin(v);
}

void begin(State s, bool has_seq, uint16_t seq) {
  current = s;
  motion_has_seq = has_seq;
  motion_seq = seq;
  cancelled = false;
}

void settle() {
  current = State::kSettling;
  since = hal::millis();
}

// `@done [N<seq>] pos=<steps> deg=<angle> [stopped]` and back to idle, holding.
void finish() {
  const int32_t pos = position();
  proto::LineWriter& line = report::event(PROTO_STR("@done"));
  if (motion_has_seq) line.seq(motion_seq);
  line.field(PROTO_STR("pos"), pos).field_milli(PROTO_STR("deg"), settings::units_to_mdeg(pos));
  if (cancelled) line.bare(PROTO_STR("stopped"));
  report::send_event();
  current = State::kIdle;
  since = hal::millis();
  if (energized) drive::hold(true);
}

void report_position(uint32_t now) {
  if (now - last_report < settings::config.pos_ms) return;
  last_report = now;
  const int32_t pos = position();
  report::event(PROTO_STR("@pos"))
      .field(PROTO_STR("pos"), pos)
      .field_milli(PROTO_STR("deg"), settings::units_to_mdeg(pos))
      .field(PROTO_STR("t"), static_cast<int32_t>(now));
  report::send_event();
}

// After a motion ends without a degree target (spin, stop, homing): the angle follows the steps.
void sync_target() {
  target_units = position();
  target_angle = settings::units_to_mdeg(target_units);
}

void poll_homing() {
  const homing::Result r = homing::poll(position());
  if (r == homing::Result::kFailed) {
    safety::raise(proto::Alarm::kHomingFailed);
    return;
  }
  if (r == homing::Result::kFound && spin_speed != 0) {
    spin_speed = 0;
    drive::stop();
  }
  if (r == homing::Result::kFound && drive::at_rest()) {
    drive::set_position(position() - homing::edge_position());
    is_homed = true;
    sync_target();
    settle();
  }
}

void poll_manual(uint32_t now) {
  if (now - last_manual < kManualPeriodMs) return;
  last_manual = now;
  const uint16_t pot = hal::read_pot();
  if (!drive::can_position()) {
    drive::run_duty(pot < kPotDeadband ? 0 : static_cast<int16_t>(pot >> 2));
    return;
  }
  const int32_t v = pot < kPotDeadband ? 0 : settings::config.max_speed * pot / 1023;
  if (v == spin_speed) return;
  spin_speed = v;
  if (v == 0) {
    drive::stop();
  } else {
    start_spin(v);
  }
}

}  // namespace

void init() {
  current = State::kIdle;
  resume_pending = false;
  motion_has_seq = false;
  energized = false;
  is_homed = false;
  spin_speed = 0;
  target_units = 0;
  target_angle = 0;
  since = last_report = last_manual = hal::millis();
  drive::init();
}

State state() {
  return safety::alarm() != proto::Alarm::kNone ? State::kAlarm : current;
}

int32_t position() {
  return drive::position();
}

int32_t speed() {
  return drive::speed();
}

bool outputs_on() {
  return energized;
}

bool homed() {
  return is_homed;
}

int32_t uncertainty_mdeg() {
  return drive::uncertainty_mdeg();
}

int32_t target_mdeg() {
  return target_angle;
}

proto::Error motion_refusal() {
  switch (state()) {
    case State::kIdle:
      return proto::Error::kNone;
    case State::kAlarm:
      return proto::Error::kAlarmLocked;
    case State::kMoving:
    case State::kSettling:
    case State::kHoming:
      return proto::Error::kBusy;
    default:
      return proto::Error::kWrongState;
  }
}

proto::Error move_to(int32_t units, int32_t mdeg, bool has_seq, uint16_t seq) {
  const proto::Error refusal = motion_refusal();
  if (refusal != proto::Error::kNone) return refusal;
  if (!drive::can_position()) return proto::Error::kNotSupported;
  const int64_t distance = static_cast<int64_t>(units) - position();
  if (distance > 2147483647LL || distance < -2147483647LL) return proto::Error::kOutOfRange;
  target_units = units;
  target_angle = mdeg;
  begin(State::kMoving, has_seq, seq);
  start_move(units);
  return proto::Error::kNone;
}

proto::Error spin(int32_t v, bool has_seq, uint16_t seq) {
  if (current != State::kSpinning || safety::alarm() != proto::Alarm::kNone) {
    const proto::Error refusal = motion_refusal();
    if (refusal != proto::Error::kNone) return refusal;
  }
  begin(State::kSpinning, has_seq, seq);
  spin_speed = v;
  start_spin(v);
  return proto::Error::kNone;
}

proto::Error stop() {
  switch (state()) {
    case State::kIdle:
    case State::kAlarm:
    case State::kSettling:
      return proto::Error::kNone;
    case State::kHold:
      resume_pending = false;
      current = held_from == State::kManual ? State::kSpinning : held_from;
      break;
    case State::kManual:
      current = State::kSpinning;
      break;
    case State::kHoming:
      current = State::kMoving;
      break;  // no home: ends like a stopped move
    default:
      break;
  }
  cancelled = current != State::kSpinning;
  spin_speed = 0;
  drive::stop();
  return proto::Error::kNone;
}

proto::Error home(bool has_seq, uint16_t seq) {
  const proto::Error refusal = motion_refusal();
  if (refusal != proto::Error::kNone) return refusal;
  if (!settings::config.home_switch) return proto::Error::kNotSupported;
  const int32_t per_rev = settings::units_per_rev_num() / settings::units_per_rev_den();
  begin(State::kHoming, has_seq, seq);
  homing::start(position(), per_rev);
  spin_speed = settings::config.home_speed;
  start_spin(spin_speed);
  return proto::Error::kNone;
}

proto::Error manual(bool on) {
  if (!on) {
    const bool held_manual = current == State::kHold && held_from == State::kManual;
    return current == State::kManual || held_manual ? stop() : proto::Error::kNone;
  }
  const proto::Error refusal = motion_refusal();
  if (refusal != proto::Error::kNone) return refusal;
  begin(State::kManual, false, 0);
  spin_speed = 0;
  energize_run();
  return proto::Error::kNone;
}

proto::Error outputs(bool on) {
  if (state() == State::kAlarm && on) return proto::Error::kAlarmLocked;
  if (state() != State::kIdle && state() != State::kAlarm) return proto::Error::kWrongState;
  energized = on;
  since = hal::millis();
  drive::hold(on);
  return proto::Error::kNone;
}

proto::Error zero() {
  if (state() == State::kAlarm) return proto::Error::kAlarmLocked;
  if (state() != State::kIdle) return proto::Error::kWrongState;
  drive::set_position(0);
  target_units = target_angle = 0;
  return proto::Error::kNone;
}

void reconfigured() {
  init();
}

void hold() {
  const State s = state();
  if (s != State::kMoving && s != State::kSpinning && s != State::kManual) return;
  held_from = s;
  current = State::kHold;
  resume_pending = false;
  drive::stop();
}

void resume() {
  if (state() == State::kHold) resume_pending = true;
}

void halt() {
  drive::halt();
  energized = false;
  is_homed = false;
  spin_speed = 0;
  resume_pending = false;
  current = State::kIdle;
  sync_target();
}

void poll() {
  if (safety::alarm() != proto::Alarm::kNone) return;
  if (!drive::poll()) {
    safety::raise(proto::Alarm::kStall);
    return;
  }
  const uint32_t now = hal::millis();
  switch (current) {
    case State::kMoving:
      if (drive::at_rest()) settle();
      break;
    case State::kSettling:
      if (now - since >= settings::config.settle_ms) finish();
      break;
    case State::kSpinning:
      report_position(now);
      if (spin_speed == 0 && drive::at_rest()) {
        sync_target();
        settle();
      }
      break;
    case State::kManual:
      report_position(now);
      poll_manual(now);
      break;
    case State::kHoming:
      poll_homing();
      break;
    case State::kHold:
      if (resume_pending && drive::at_rest()) {
        resume_pending = false;
        current = held_from;
        if (held_from == State::kManual) spin_speed = 0;  // the next pot reading restarts it
        if (held_from == State::kMoving) start_move(target_units);
        if (held_from == State::kSpinning && spin_speed != 0) start_spin(spin_speed);
      }
      break;
    case State::kIdle:
      if (energized && settings::config.idle_ms > 0 &&
          now - since >= static_cast<uint32_t>(settings::config.idle_ms)) {
        outputs(false);
      }
      break;
    default:
      break;
  }
}

}  // namespace machine
