// The machine configuration: live values, EEPROM storage (version + CRC-16) and the key table
// behind GET/SET. Defaults come from machine_defaults.h, generated from the machine profile.
#pragma once

#include <stdint.h>

#include "protocol/codes.h"
#include "protocol/platform.h"

namespace settings {

enum MotorType : uint8_t { kStepper = 0, kDc = 1 };

// Field order is by size so that the layout has no padding on either compiler.
struct Config {
  int32_t max_speed;      // steps/s (stepper) or encoder counts/s (DC)
  int32_t accel;          // steps/s^2 (or counts/s^2)
  int32_t idle_ms;        // outputs off after this long idle; 0: never
  int32_t encoder_cpr;    // quadrature counts per gear-motor output turn; 0: none
  uint16_t steps_rev;     // full steps per motor revolution
  uint16_t gear_motor;    // pinion teeth
  uint16_t gear_platter;  // ring gear teeth
  uint16_t settle_ms;     // after motion, before `@done`
  uint16_t pos_ms;        // period of `@pos` while spinning
  uint16_t home_speed;    // steps/s while seeking the home switch
  uint16_t kp;            // DC speed loop: duty per count/s of error, x1/256
  uint16_t ki;            // DC speed loop: integral gain per second, x1/256
  uint8_t motor;          // MotorType
  uint8_t step_mode;      // 1 full step, 2 half step
  uint8_t invert;         // 1: reverse the motor's direction
  uint8_t run_duty;       // ENA/ENB while moving
  uint8_t hold_duty;      // ENA/ENB while holding
  uint8_t pwm_min;        // DC: lowest duty that turns the motor
  uint8_t pwm_max;        // DC: highest duty
  uint8_t home_switch;    // 1: a home switch or index pulse is fitted
};

// The live configuration; change it only through set() or the load functions.
extern Config config;

// Loads the stored configuration; false (and defaults in use) when it is missing, of another
// version or fails its CRC.
bool load();
// Puts the compiled-in defaults in use (EEPROM is untouched until save()).
void load_defaults();
// Writes the live configuration to EEPROM and verifies it; false when the read-back differs.
bool save();

// Number of keys in the GET/SET table.
uint8_t key_count();
// Name of key i.
proto::FlashStr key_name(uint8_t i);
// Index of the key spelled text[0..len), or -1.
int8_t find_key(const char* text, uint8_t len);
// Current value of key i.
int32_t get(uint8_t i);
// Range-checks and sets key i: kOutOfRange when outside its range or inconsistent with others.
proto::Error set(uint8_t i, int32_t value);

// Motor steps (or encoder counts) per platter revolution as num / den.
int32_t units_per_rev_num();
int32_t units_per_rev_den();
// Milli-degrees to the nearest step; false when the result does not fit a position.
bool mdeg_to_units(int32_t mdeg, int32_t* units);
// A position in steps as milli-degrees, rounded to nearest (saturates at the int32 range).
int32_t units_to_mdeg(int32_t units);

// CRC-16/CCITT-FALSE of a byte range (EEPROM record check).
uint16_t crc16(const uint8_t* data, uint16_t len);

}  // namespace settings
