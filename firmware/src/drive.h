// The motor behind the machine, as configured: the stepper (planner and step ISR) or the DC gear
// motor. The machine's state logic calls only this, whichever motor it is.
#pragma once

#include <stdint.h>

namespace drive {

// True when the configuration is a DC gear motor.
bool is_dc();
// True when the motor can position itself (stepper, or DC with an encoder).
bool can_position();
// After reset or reconfiguration: everything stopped and free, position 0.
void init();
// True when nothing is planned and the motor has come to rest.
bool at_rest();
// Moves to `target` steps (counts), energized at the run duty.
void move_to(int32_t target);
// Runs at `speed` steps (counts) per second, signed.
void spin(int32_t speed);
// DC without encoder: drives at a fixed duty, signed (manual mode).
void run_duty(int16_t duty);
// Decelerates to rest.
void stop();
// At rest: coils held at the hold duty (stepper), or everything free.
void hold(bool on);
// Stops at once with every output off (alarms).
void halt();
// Main-loop work: planning (stepper) or the control loop (DC); false on a stall.
bool poll();
int32_t position();
// Redefines the current position (ZERO, homing).
void set_position(int32_t pos);
// Signed speed in steps (counts) per second.
int32_t speed();
// Uncertainty of the angle in milli-degrees (DC without encoder), else 0.
int32_t uncertainty_mdeg();

}  // namespace drive
