// Set-up of the chip layer's peripherals, called once by main() (each .cpp in src/avr/ also
// implements its part of hal.h).
#pragma once

namespace board {

// Pins, UART, timers, ADC and encoder interrupts; interrupts stay off.
void init();
// The watchdog at about 250 ms, after setup() (which may take longer: EEPROM, banner).
void start_watchdog();

// Parts of init(), one per file.
void serial_init();
void step_timer_init();
void outputs_init();
void inputs_init();
void system_init();

}  // namespace board
