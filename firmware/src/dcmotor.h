// DC gear motor on bridge A: direction on IN1/IN2, PWM on ENA, brake with both inputs high.
// With an encoder: PI speed loop on counts and positioning; stall detection. With only an
// index pulse (the home input) the angle is estimated from time, with its uncertainty.
// Positions are encoder counts, or milli-degrees of the estimate when there is no encoder.
#pragma once

#include <stdint.h>

namespace dcmotor {

constexpr uint16_t kPeriodMs = 10;         // control loop period
constexpr uint16_t kStallMs = 500;         // driven without counts this long: stall
constexpr int32_t kPositionTolerance = 2;  // counts from the target that count as arrived

// After reset or a configuration change: braked off, position 0.
void init();
// True when an encoder is configured (closed loop and MOVE possible).
bool has_encoder();
// Starts a closed-loop move to `target` counts; needs an encoder.
void move_to(int32_t target);
// Runs at `speed` units/s (signed): closed loop with an encoder, PWM feed-forward without.
void spin(int32_t speed);
// Runs at a fixed duty (manual mode), signed -255..255.
void drive_duty(int16_t duty);
// Ramps to rest and brakes.
void stop();
// Brakes at once and drops the motion (alarms).
void halt();
// Outputs free (no brake, no PWM).
void release();
// True when the motor has no motion planned and has come to rest.
bool at_rest();
// From the main loop: runs the control loop every kPeriodMs; false when it detected a stall.
bool poll();
// Position: counts, or estimated milli-degrees without an encoder.
int32_t position();
// Redefines the current position (ZERO, homing).
void set_position(int32_t pos);
// Measured speed in units/s.
int32_t speed();
// Uncertainty of position() in milli-degrees: 0 with an encoder.
int32_t uncertainty_mdeg();

}  // namespace dcmotor
