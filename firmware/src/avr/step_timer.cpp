// Timer1 as the step timer: free-running at 16 MHz, each event scheduled with OCR1A += interval.
// Intervals above 16 bits are served in 32768-cycle parts without calling the core, so slow
// steps (down to one a second) keep their exact timing.
#include <avr/interrupt.h>
#include <avr/io.h>

#include "../firmware.h"
#include "../hal.h"
#include "board.h"

namespace {

constexpr uint16_t kPart = 32768;     // one part of a long interval
constexpr uint16_t kMinCycles = 256;  // shorter would schedule the compare in the past
uint32_t pending;  // cycles of the current interval still to wait after this compare

// Sets the next compare `cycles` after the previous one.
inline void schedule(uint32_t cycles) {
  if (cycles < kMinCycles) cycles = kMinCycles;
  if (cycles > 65535) {
    pending = cycles - kPart;
    OCR1A += kPart;
  } else {
    pending = 0;
    OCR1A += static_cast<uint16_t>(cycles);
  }
}

}  // namespace

void board::step_timer_init() {
  TCCR1A = 0;
  TCCR1B = _BV(CS10);  // normal mode, no prescaler
  TIMSK1 = 0;
}

void hal::step_timer_start(uint32_t cycles) {
  const uint8_t saved = SREG;
  cli();
  OCR1A = TCNT1;
  schedule(cycles);
  TIFR1 = _BV(OCF1A);
  TIMSK1 |= _BV(OCIE1A);
  SREG = saved;
}

void hal::step_timer_stop() {
  TIMSK1 &= ~_BV(OCIE1A);
}

ISR(TIMER1_COMPA_vect) {
  if (pending != 0) {
    schedule(pending);
    return;
  }
  const uint32_t next = firmware::on_step_timer();
  if (next == 0) {
    TIMSK1 &= ~_BV(OCIE1A);
  } else {
    schedule(next);
  }
}
