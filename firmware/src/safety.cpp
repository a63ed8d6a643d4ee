#include "safety.h"

#include "hal.h"
#include "machine.h"
#include "report.h"

namespace safety {
namespace {
proto::Alarm latched = proto::Alarm::kNone;
}

void init() {
  latched = proto::Alarm::kNone;
  if (hal::reset_was_watchdog()) raise(proto::Alarm::kWatchdog);
}

void raise(proto::Alarm a) {
  machine::halt();
  if (latched != proto::Alarm::kNone) return;
  latched = a;
  hal::set_led(true);
  report::alarm(a);
}

proto::Alarm alarm() {
  return latched;
}

proto::Error clear() {
  if (latched == proto::Alarm::kNone) return proto::Error::kNone;
  if (hal::estop_active()) return proto::Error::kAlarmLocked;
  latched = proto::Alarm::kNone;
  hal::set_led(false);
  return proto::Error::kNone;
}

void poll() {
  hal::watchdog_kick();
  if (hal::estop_active()) raise(proto::Alarm::kEstop);
}

}  // namespace safety
