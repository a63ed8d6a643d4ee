// Chip layer entry point: sets up the ATmega328P and runs the firmware core's loop.
#include <avr/interrupt.h>
#include <avr/io.h>

#include "../command.h"
#include "../hal.h"
#include "../report.h"
#include "cpu_map.h"
#include "serial.h"

int main() {
  LED_DDR |= _BV(LED_BIT);
  serial_init();
  sei();
  report::boot();
  for (;;) {
    int16_t c = serial_read();
    if (c >= 0) command::receive(static_cast<char>(c));
  }
}
