// Outputs: L298N IN1..IN4 on one port, ENA/ENB as Timer2 hardware PWM, the status LED.
#include <avr/io.h>

#include "../hal.h"
#include "board.h"
#include "cpu_map.h"

void board::outputs_init() {
  COIL_PORT &= ~COIL_MASK;
  COIL_DDR |= COIL_MASK;
  ENA_DDR |= _BV(ENA_BIT);
  ENB_DDR |= _BV(ENB_BIT);
  LED_DDR |= _BV(LED_BIT);
  // Timer2 fast PWM, clock / 8: 7.8 kHz, inside the L298N's switching range.
  TCCR2A = _BV(WGM21) | _BV(WGM20);
  TCCR2B = _BV(CS21);
  OCR2A = OCR2B = 0;
}

void hal::set_bridge_inputs(uint8_t in1_to_in4) {
  // One write changes all four inputs; the ISRs that call this cannot interrupt each other.
  COIL_PORT = (COIL_PORT & ~COIL_MASK) | ((in1_to_in4 << COIL_SHIFT) & COIL_MASK);
}

// Duty 0 and 255 disconnect the compare output and hold the pin low or high: fast PWM gives a
// one-count pulse at 0, and a steady level is unambiguous for any observer at 255.
void hal::set_enable_duty(uint8_t ena, uint8_t enb) {
  // The latches first: simavr (like an observer of the port) sees a connected compare output
  // follow a port write, so the port is written only while the output is about to change mode.
  if (ena == 255) {
    ENA_PORT |= _BV(ENA_BIT);
  } else {
    ENA_PORT &= ~_BV(ENA_BIT);
  }
  if (enb == 255) {
    ENB_PORT |= _BV(ENB_BIT);
  } else {
    ENB_PORT &= ~_BV(ENB_BIT);
  }
  uint8_t com = 0;
  if (ena != 0 && ena != 255) com |= _BV(COM2A1);
  if (enb != 0 && enb != 255) com |= _BV(COM2B1);
  OCR2A = ena;
  OCR2B = enb;
  TCCR2A = static_cast<uint8_t>((TCCR2A & ~(_BV(COM2A1) | _BV(COM2B1))) | com);
}

void hal::set_led(bool on) {
  if (on) {
    LED_PORT |= _BV(LED_BIT);
  } else {
    LED_PORT &= ~_BV(LED_BIT);
  }
}
