// Inputs: quadrature encoder (INT0 on A, PCINT20 on B, x4 decoding in two tiny ISRs), home
// switch and e-stop (active low, debounced here), potentiometer on ADC0.
#include <avr/interrupt.h>
#include <avr/io.h>

#include "../hal.h"
#include "board.h"
#include "cpu_map.h"

namespace {

constexpr uint8_t kHomeStableMs = 2;     // the home edge must hold this long
constexpr uint8_t kEstopReleaseMs = 20;  // e-stop acts at once, releases only when steady

volatile int32_t encoder;

// A switch read through a time debounce: a new level counts once it held `stable_ms`.
struct Debounced {
  bool level;
  bool candidate;
  uint32_t since;

  bool update(bool raw, uint8_t stable_ms) {
    const uint32_t now = hal::millis();
    if (raw != candidate) {
      candidate = raw;
      since = now;
    }
    if (candidate != level && now - since >= stable_ms) level = candidate;
    return level;
  }
};

Debounced home;
Debounced estop;

bool pin_low(uint8_t bit) {
  return !(INPUT_PIN & _BV(bit));
}

}  // namespace

void board::inputs_init() {
  DDRD &= ~(_BV(ENC_A_BIT) | _BV(ENC_B_BIT) | _BV(HOME_BIT) | _BV(ESTOP_BIT));
  INPUT_PORT |= _BV(ENC_A_BIT) | _BV(ENC_B_BIT) | _BV(HOME_BIT) | _BV(ESTOP_BIT);  // pull-ups
  EICRA = _BV(ISC00);  // INT0 on any change of A
  EIMSK = _BV(INT0);
  PCMSK2 = _BV(PCINT20);  // B only: the switches are polled
  PCICR = _BV(PCIE2);
  ADMUX = _BV(REFS0) | POT_ADC_CHANNEL;                       // AVcc reference
  ADCSRA = _BV(ADEN) | _BV(ADPS2) | _BV(ADPS1) | _BV(ADPS0);  // 125 kHz ADC clock
  home.level = home.candidate = pin_low(HOME_BIT);
  estop.level = estop.candidate = pin_low(ESTOP_BIT);
}

bool hal::home_active() {
  return home.update(pin_low(HOME_BIT), kHomeStableMs);
}

bool hal::estop_active() {
  if (pin_low(ESTOP_BIT)) {
    estop.level = estop.candidate = true;  // pressing never waits for a debounce
    estop.since = hal::millis();
    return true;
  }
  return estop.update(false, kEstopReleaseMs);
}

int32_t hal::encoder_count() {
  int32_t c;
  do {
    c = encoder;
  } while (c != encoder);
  return c;
}

uint16_t hal::read_pot() {
  ADCSRA |= _BV(ADSC);
  while (ADCSRA & _BV(ADSC)) {
  }
  return ADC;
}

// A changed: forward when A and B now differ.
ISR(INT0_vect) {
  const uint8_t pins = INPUT_PIN;
  encoder += ((pins >> ENC_A_BIT) & 1) != ((pins >> ENC_B_BIT) & 1) ? 1 : -1;
}

// B changed: forward when A and B are now equal.
ISR(PCINT2_vect) {
  const uint8_t pins = INPUT_PIN;
  encoder += ((pins >> ENC_A_BIT) & 1) == ((pins >> ENC_B_BIT) & 1) ? 1 : -1;
}
