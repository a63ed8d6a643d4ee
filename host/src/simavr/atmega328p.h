// Internal to the harness: the ATmega328P registers it reads and the turntable's pins
// (firmware/src/avr/cpu_map.h), shared by simulated_board.cpp and board_wiring.cpp.
#pragma once

#include <stdint.h>

#include "simavr/simulated_board.h"

namespace avrsim {
namespace chip {

// ATmega328P data-space addresses (datasheet, "Register Summary"): simavr has no header for them.
constexpr uint16_t kPortb = 0x25;
constexpr uint16_t kPind = 0x29;
constexpr uint16_t kPortd = 0x2B;
constexpr uint16_t kMcusr = 0x54;
constexpr uint16_t kTccr2a = 0xB0;
constexpr uint16_t kUcsr0a = 0xC0;
constexpr uint16_t kUcsr0b = 0xC1;
constexpr uint16_t kUbrr0l = 0xC4;
constexpr uint16_t kUbrr0h = 0xC5;
constexpr uint8_t kU2x0 = 1 << 1;
constexpr uint8_t kRxen0 = 1 << 4;
constexpr uint8_t kExtrf = 1 << 1;
constexpr uint8_t kCom2aMask = 0xC0;
constexpr uint8_t kCom2bMask = 0x30;

// Pins of firmware/src/avr/cpu_map.h.
constexpr int kCoilShift = 1;  // IN1..IN4 on PC1..PC4
constexpr int kEnaPortBBit = 3;
constexpr int kEnbPortDBit = 3;
constexpr int kLedPortBBit = 5;
constexpr uint8_t kInputBits[] = {2, 4, 5, 6};  // Input order: encoder A, B, home, e-stop
constexpr uint8_t kInputMask = (1 << 2) | (1 << 4) | (1 << 5) | (1 << 6);

constexpr uint32_t kFlashBytes = 32768;
constexpr uint32_t kEepromBytes = 1024;

}  // namespace chip

// The board behind a libsimavr callback's parameter.
inline SimulatedBoard* board_of(void* param) {
  return static_cast<SimulatedBoard*>(param);
}

}  // namespace avrsim
