// Chip layer entry point: sets up the ATmega328P, then runs the firmware core's main loop.
#include <avr/interrupt.h>

#include "../firmware.h"
#include "board.h"

int main() {
  board::init();
  sei();
  firmware::setup();
  board::start_watchdog();
  for (;;) firmware::poll();
}
