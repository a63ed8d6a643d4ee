// Step execution in the step timer ISR and coil sequencing on the L298N. The ISR only adds and
// counts (Klipper style): the planner precomputes each segment's interval and its change.
#pragma once

#include <stdint.h>

namespace stepper {

// `count` steps in direction `dir` (+1/-1); the first comes `interval` after the previous
// event and each next one `add` later or earlier. Intervals are in CPU cycles x 256.
// ramp_end and ramp tell the planner where a cut segment leaves the trapezoid: the ramp index
// after its last step, and +1/-1/0 for accelerating, decelerating or steady.
struct Segment {
  uint32_t interval;
  int32_t add;
  uint32_t ramp_end;
  uint16_t count;
  int8_t dir;
  int8_t ramp;
};

constexpr uint8_t kQueueSize = 8;  // a power of two

// Empties the queue, stops the timer and sets the phase to 0 (after reset).
void init();
// True when no more segments fit.
bool queue_full();
// Queues a segment and starts the timer when it is stopped.
void push(const Segment& s);
// True while the timer runs or segments wait.
bool running();
// Stops at once and drops the queue (e-stop, alarms): steps are not lost from position().
void abort();
// Drops the queued segments and shortens the running one to about 2 ms of steps (time to plan
// the deceleration that follows), so that a stop starts decelerating at once; returns the ramp
// index where the running segment now ends (0 when stopped) and its direction.
uint32_t cut(int8_t* direction);

// Position in steps (safe to call from the main loop).
int32_t position();
// Redefines the current position (ZERO, homing) while stopped.
void set_position(int32_t steps);

// Coil pattern IN1..IN4 (bits 0..3) of half-step phase 0..7; full steps use the odd phases.
uint8_t coil_pattern(uint8_t phase);
// Drives the coils of the current phase at `duty` on ENA/ENB, or frees them (duty 0).
void energize(uint8_t duty);

// The step timer ISR body: one step, then the cycles to the next, or 0 when the queue is empty.
uint32_t on_timer();

}  // namespace stepper
