// The firmware core's entry points, called by the chip layer (src/avr/main.cpp and its ISRs)
// or by a host stand-in (unit tests, the simulator). Board-independent: all I/O goes through hal.h.
#pragma once

#include <stdint.h>

namespace firmware {

// Once after reset: loads the configuration from EEPROM, sends the `@boot` banner.
void setup();
// From the main loop, as often as possible: commands, planner, safety, reports.
void poll();
// From the UART receive ISR, for every byte: real-time bytes act at once, others are queued
// for poll().
void on_serial_byte(uint8_t byte);
// From the step timer ISR: does this event's step and returns the CPU cycles until the next
// event, or 0 to stop the timer. Short and division-free.
uint32_t on_step_timer();

}  // namespace firmware
