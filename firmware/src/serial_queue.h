// The receive queue between the UART ISR and the main loop: a ring larger than one command
// line. When it overflows, the rest of the line is dropped and the main loop gets kOverflow at
// its end, so a damaged line is answered `err code=13`, never executed.
#pragma once

#include <stdint.h>

namespace serial_queue {

constexpr uint8_t kSize = 128;        // a power of two, more than proto::kMaxCommandLine + 1
constexpr int16_t kOverflow = 0x100;  // pop() value that stands for a line lost to overflow

// Empties the queue.
void init();
// From the receive ISR: queues one byte (real-time bytes never come here).
void push(uint8_t byte);
// The next byte, kOverflow, or -1 when the queue is empty.
int16_t pop();

}  // namespace serial_queue
