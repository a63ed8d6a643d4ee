// The alarm latch: e-stop, stall, homing failure and watchdog alarms stop the motor, switch the
// outputs off and refuse motion until CLEAR, which succeeds only when the cause is gone.
#pragma once

#include "protocol/codes.h"

namespace safety {

// After reset: no alarm, or the watchdog alarm when the watchdog caused the reset.
void init();
// Latches `a` (the first cause is kept), halts the motor and sends `@alarm`.
void raise(proto::Alarm a);
// The latched alarm, or kNone.
proto::Alarm alarm();
// Unlatches: kAlarmLocked while the e-stop input is still active, kNone when cleared.
proto::Error clear();
// From the main loop: watches the e-stop input and kicks the watchdog.
void poll();

}  // namespace safety
