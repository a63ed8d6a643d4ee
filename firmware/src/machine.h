// The machine's state and its transitions (PROTOCOL.md "States"): what motion runs, the
// commanded angle, `@done` after the settle time, `@pos` while spinning, feed hold and resume,
// outputs on/off and the idle timeout. Commands call in here; safety calls halt().
#pragma once

#include <stdint.h>

#include "protocol/codes.h"

namespace machine {

// After reset: idle, outputs off, position 0, not homed.
void init();
// From the main loop: planning, settling, events, manual speed, idle timeout.
void poll();

proto::State state();
// Position in steps (stepper) or counts (DC).
int32_t position();
// Signed speed in steps (counts) per second.
int32_t speed();
bool outputs_on();
// True after a successful HOME and until an alarm or a reconfiguration.
bool homed();
// Uncertainty of the reported angle (DC without encoder), 0 when exact.
int32_t uncertainty_mdeg();
// The commanded angle in milli-degrees, from which relative degree moves count.
int32_t target_mdeg();

// Moves to `units` (steps or counts), commanded as `mdeg`; @done carries `seq` when has_seq.
proto::Error move_to(int32_t units, int32_t mdeg, bool has_seq, uint16_t seq);
// Continuous rotation at `speed` units/s (signed, nonzero); a new speed while spinning is fine.
proto::Error spin(int32_t speed, bool has_seq, uint16_t seq);
// Decelerates and cancels the motion (its @done says `stopped`); ends manual mode.
proto::Error stop();
// Seeks the home switch; the closing edge becomes position 0.
proto::Error home(bool has_seq, uint16_t seq);
// Manual mode: speed from the potentiometer until MANUAL off.
proto::Error manual(bool on);
// Outputs on (holding) or off (free); only at rest.
proto::Error outputs(bool on);
// The current position becomes 0 steps and 0 degrees; only at rest.
proto::Error zero();
// Kind of error a motion command gets now: kNone when idle.
proto::Error motion_refusal();
// The motor type or geometry changed: forget positions and homing.
void reconfigured();

// Real-time `!`: decelerate and hold; `~`: resume the held motion.
void hold();
void resume();
// Stops at once with outputs off (alarms).
void halt();

}  // namespace machine
