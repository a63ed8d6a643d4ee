// The thin hardware interface between the board-independent firmware core (src/) and the
// chip layer (src/avr/). Host builds provide their own: tests/firmware/fake_hal.cpp for the
// unit tests, host/src/sim/ for the simulator. Everything here is cheap and never blocks long.
#pragma once

#include <stdint.h>

namespace hal {

// Queues bytes for the UART; waits while the transmit buffer is full.
void serial_write(const char* data, uint8_t len);
// Milliseconds since reset, wrapping after about 49 days.
uint32_t millis();

// L298N inputs IN1..IN4 as bits 0..3, all four changed at once.
void set_bridge_inputs(uint8_t in1_to_in4);
// L298N enables as PWM duty 0..255: ENA (bridge A) and ENB (bridge B).
void set_enable_duty(uint8_t ena, uint8_t enb);

// Arms the step timer: firmware::on_step_timer() first runs `cycles` CPU cycles (16 MHz) from
// now, then again after each interval it returns, until it returns 0.
void step_timer_start(uint32_t cycles);
// Stops the step timer at once (e-stop); on_step_timer() is not called until the next start.
void step_timer_stop();

// Input levels after debouncing as seen by the core: true means active (switch closed).
bool home_active();
bool estop_active();
// Quadrature encoder position in counts (signed, wraps), counted by the chip layer's ISR.
int32_t encoder_count();
// Potentiometer on A0: 0..1023.
uint16_t read_pot();

// EEPROM bytes 0..1023.
void eeprom_read(uint16_t address, void* data, uint16_t length);
// Writes only the bytes that differ (EEPROM wears).
void eeprom_write(uint16_t address, const void* data, uint16_t length);

// Restarts the watchdog's timeout (about 250 ms).
void watchdog_kick();
// Why the chip last reset (the core raises the watchdog alarm after a watchdog reset).
bool reset_was_watchdog();
// Resets the chip (Ctrl-X, soft reset); does not return.
void restart();

void set_led(bool on);

// Holds off the interrupts that call into the core (step timer, UART receive) while the main
// loop reads or changes what it shares with them; returns the state for irq_restore().
// Host stand-ins that call the core from one thread may return 0 and do nothing.
uint8_t irq_save();
// Restores what irq_save() returned.
void irq_restore(uint8_t saved);

}  // namespace hal
