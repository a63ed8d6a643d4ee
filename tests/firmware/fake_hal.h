// A host stand-in for the chip layer: simulated time with the step timer, recorded outputs,
// settable inputs, 1 KiB of EEPROM, and an optional DC motor model for the encoder.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace fake_hal {

// Thrown by hal::restart(), which on the chip does not return.
struct Restarted {};

// One call of firmware::on_step_timer(): when, and the coil pattern it left on IN1..IN4.
struct StepEvent {
  uint64_t cycle;
  uint8_t coils;
};

// Power-on state: time 0, inputs released, outputs low, no events; EEPROM erased unless kept.
void reset(bool keep_eeprom = false);
// Everything written to the UART since the last take_output().
std::string take_output();
// Sets the value hal::millis() returns (without running anything).
void set_millis(uint32_t ms);
// Runs simulated time: step timer events when due, firmware::poll() every `poll_us`.
void advance_ms(uint32_t ms, uint32_t poll_us = 100);
uint64_t cycle();

// Every step timer event since reset (cleared by take_steps()).
std::vector<StepEvent> take_steps();
bool step_timer_armed();
uint8_t bridge_inputs();
uint8_t ena();
uint8_t enb();
bool led();

// True when ENA/ENB or IN1..IN4 were driven (even for a moment) since the last call.
bool outputs_driven_since_last_check();

void set_home(bool active);
void set_estop(bool active);
void set_pot(uint16_t value);
void set_encoder(int32_t count);
void set_watchdog_reset(bool was_watchdog);
uint32_t watchdog_kicks();

uint8_t* eeprom();
// Makes EEPROM writes silently fail (worn cell) from now on.
void break_eeprom();

// DC motor model on bridge A: speed follows duty (counts/s at full duty, 20 ms lag);
// an index pulse every `counts_per_index` counts when nonzero. stalled: the shaft is blocked.
void set_dc_model(bool on, double counts_per_s_at_full = 2000, int32_t counts_per_index = 0);
void set_dc_stalled(bool stalled);
double dc_speed();

}  // namespace fake_hal
