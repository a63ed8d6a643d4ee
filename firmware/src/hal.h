// The thin hardware interface between the board-independent firmware core (src/) and the
// chip layer (src/avr/). Host builds (unit tests, the simulator) provide their own.
#pragma once

#include <stdint.h>

namespace hal {

// Queues bytes for the UART; waits while the transmit buffer is full.
void serial_write(const char* data, uint8_t len);
// Milliseconds since reset, wrapping after about 49 days.
uint32_t millis();

}  // namespace hal
