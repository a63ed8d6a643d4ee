// The firmware core's entry points (firmware.h): real-time bytes, the main loop pass, the step
// timer.
#include "firmware.h"

#include "command.h"
#include "hal.h"
#include "machine.h"
#include "protocol/codes.h"
#include "report.h"
#include "safety.h"
#include "serial_queue.h"
#include "settings.h"
#include "stepper.h"

namespace firmware {
namespace {

// Real-time requests noted by the receive ISR and acted on by poll().
enum : uint8_t { kStatus = 1, kHold = 2, kResume = 4, kReset = 8 };
volatile uint8_t requests;

// Takes and clears the pending real-time requests.
uint8_t take_requests() {
  const uint8_t saved = hal::irq_save();
  const uint8_t r = requests;
  requests = 0;
  hal::irq_restore(saved);
  return r;
}

void status_event() {
  proto::LineWriter& line = report::event(PROTO_STR("@status"));
  report::status_fields(line);
  report::send_event();
}

}  // namespace

void setup() {
  requests = 0;
  serial_queue::init();
  command::init();
  report::init();
  const bool stored = settings::load();
  machine::init();
  report::boot();
  // `@boot` first, so that the host sees the banner before any alarm.
  safety::init();
  if (!stored) {
    report::event(PROTO_STR("@warn")).field(PROTO_STR("msg"), PROTO_STR("config_defaults"));
    report::send_event();
  }
}

void poll() {
  safety::poll();
  const uint8_t r = take_requests();
  if (r & kReset) {
    machine::halt();
    hal::restart();
  }
  if (r & kHold) machine::hold();
  if (r & kResume) machine::resume();
  if (r & kStatus) status_event();
  // One line at most per pass, so that motion planning is never starved by a burst of input.
  for (int16_t c; (c = serial_queue::pop()) >= 0;) {
    if (c == serial_queue::kOverflow) {
      command::overflow();
      break;
    }
    command::receive(static_cast<char>(c));
    if (c == '\n' || c == '\r') break;
  }
  machine::poll();
}

void on_serial_byte(uint8_t byte) {
  switch (byte) {
    case proto::kRealtimeStatus:
      requests |= kStatus;
      break;
    case proto::kRealtimeStop:
      requests |= kHold;
      break;
    case proto::kRealtimeResume:
      requests |= kResume;
      break;
    case proto::kRealtimeReset:
      requests |= kReset;
      break;
    default:
      serial_queue::push(byte);
  }
}

uint32_t on_step_timer() {
  return stepper::on_timer();
}

}  // namespace firmware
