// Trapezoidal motion planning for the stepper (main loop side): turns a move, a spin speed or
// a stop into stepper segments, doing the square roots and divisions here so that the step ISR
// only adds. Each segment's total time equals the exact trapezoid's to a fraction of a cycle.
#pragma once

#include <stdint.h>

namespace planner {

// Forgets any plan; the motor is taken to be at rest.
void init();
// Plans a move of `steps` (signed) from rest with the configured acceleration and max speed.
void move(int32_t steps);
// Ramps from the current motion to a continuous rotation at `speed` steps/s (signed, nonzero).
void spin(int32_t speed);
// Decelerates to rest as fast as the acceleration allows; a move's remaining steps are dropped.
void stop();
// True while steps remain to be queued.
bool active();
// Queues up to `max_segments` while the stepper has room; call from every main loop pass (a
// few per pass keep the loop's other work, such as replies, from waiting on a long ramp).
void fill(uint8_t max_segments);
// Signed speed in steps/s planned at the end of the queue.
int32_t speed();
// Steps still to be planned of the current move (0 when spinning or idle).
int32_t remaining();

}  // namespace planner
