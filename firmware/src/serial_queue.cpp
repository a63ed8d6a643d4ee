#include "serial_queue.h"

#include "hal.h"

namespace serial_queue {
namespace {

// Marks the end of a line that lost bytes. A NUL from the wire is queued as kNulStandIn instead,
// a byte the line reader refuses just the same (bad_character), so that a line with a NUL is
// answered `err code=3` and never read as if the NUL were not there.
constexpr uint8_t kOverflowMark = 0x00;
constexpr uint8_t kNulStandIn = 0xFF;

volatile uint8_t ring[kSize];
volatile uint8_t head;   // written by the ISR
volatile uint8_t tail;   // written by the main loop
volatile bool dropping;  // the ISR lost a byte of the current line
volatile bool end_lost;  // ... and its line end too: pop() reports the overflow when drained

bool put(uint8_t byte) {
  const uint8_t next = (head + 1) & (kSize - 1);
  if (next == tail) return false;
  ring[head] = byte;
  head = next;
  return true;
}

}  // namespace

void init() {
  head = tail = 0;
  dropping = end_lost = false;
}

void push(uint8_t byte) {
  if (byte == kOverflowMark) byte = kNulStandIn;
  const bool line_end = byte == '\n' || byte == '\r';
  if (dropping) {
    // Keep dropping until the line's end can be replaced by the overflow mark.
    if (line_end) {
      if (put(kOverflowMark)) {
        dropping = end_lost = false;
      } else {
        end_lost = true;
      }
    }
    return;
  }
  if (!put(byte)) dropping = true;
}

int16_t pop() {
  if (head == tail) {
    if (!end_lost) return -1;
    const uint8_t saved = hal::irq_save();
    const bool lost = end_lost && head == tail;
    if (lost) dropping = end_lost = false;
    hal::irq_restore(saved);
    return lost ? kOverflow : -1;
  }
  const uint8_t c = ring[tail];
  tail = (tail + 1) & (kSize - 1);
  return c == kOverflowMark ? kOverflow : c;
}

}  // namespace serial_queue
