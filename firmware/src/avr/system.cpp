// Time, EEPROM, watchdog, reset and interrupt masking for the core.
#include <avr/eeprom.h>
#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/wdt.h>

#include "../hal.h"
#include "board.h"

namespace {

constexpr uint16_t kSoftResetMagic = 0x5AFE;

volatile uint32_t ms;
// Set in .init3, before .bss is cleared: it must live outside .bss.
uint8_t reset_flags __attribute__((section(".noinit")));
// Survives a reset: tells a requested restart (Ctrl-X) from a watchdog timeout.
uint16_t soft_reset __attribute__((section(".noinit")));

}  // namespace

// Runs before main(): after a watchdog reset the watchdog stays on at 15 ms and must be
// stopped before the C++ start-up code can take that long.
extern "C" void early_reset_cause() __attribute__((naked, used, section(".init3")));
extern "C" void early_reset_cause() {
  reset_flags = MCUSR;
  MCUSR = 0;
  wdt_disable();
}

void board::system_init() {
  // Timer0 CTC at 1 kHz (16 MHz / 64 / 250): exact milliseconds.
  TCCR0A = _BV(WGM01);
  TCCR0B = _BV(CS01) | _BV(CS00);
  OCR0A = 249;
  TIMSK0 = _BV(OCIE0A);
}

void board::init() {
  outputs_init();  // outputs low first: the bridge must not drive anything at power-on
  system_init();
  serial_init();
  step_timer_init();
  inputs_init();
}

void board::start_watchdog() {
  wdt_enable(WDTO_250MS);
}

uint32_t hal::millis() {
  uint32_t t;
  do {
    t = ms;
  } while (t != ms);
  return t;
}

void hal::eeprom_read(uint16_t address, void* data, uint16_t length) {
  eeprom_read_block(data, reinterpret_cast<const void*>(address), length);
}

void hal::eeprom_write(uint16_t address, const void* data, uint16_t length) {
  const uint8_t* bytes = static_cast<const uint8_t*>(data);
  for (uint16_t i = 0; i < length; ++i) {
    wdt_reset();  // a byte takes 3.4 ms: a whole record is close to the watchdog's timeout
    eeprom_update_byte(reinterpret_cast<uint8_t*>(address + i), bytes[i]);
  }
}

void hal::watchdog_kick() {
  wdt_reset();
}

bool hal::reset_was_watchdog() {
  const bool requested = soft_reset == kSoftResetMagic;
  soft_reset = 0;
  return (reset_flags & _BV(WDRF)) && !requested;
}

void hal::restart() {
  soft_reset = kSoftResetMagic;
  cli();
  wdt_enable(WDTO_15MS);
  for (;;) {
  }
}

uint8_t hal::irq_save() {
  const uint8_t s = SREG;
  cli();
  return s;
}

void hal::irq_restore(uint8_t saved) {
  SREG = saved;
}

// Nested: the step timer may interrupt the clock (Timer1 must never wait for it).
ISR(TIMER0_COMPA_vect, ISR_NOBLOCK) {
  ms = ms + 1;
}
