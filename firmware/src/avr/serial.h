// UART0 at 115200 baud with interrupt-driven receive and transmit ring buffers.
#pragma once

#include <stdint.h>

// Configures UART0 and enables its interrupts.
void serial_init();
// Next received byte, or -1 when none is waiting.
int16_t serial_read();
