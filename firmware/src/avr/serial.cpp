// UART0 at 115200 baud: the receive ISR hands every byte to the core at once (real-time bytes
// act there, the rest is queued); transmit from a ring buffer drained by the UDRE interrupt.
#include <avr/interrupt.h>
#include <avr/io.h>

#include "../firmware.h"
#include "../hal.h"
#include "board.h"
#include "protocol/codes.h"

namespace {

constexpr uint8_t kTxSize = 128;  // a power of two: the index wraps with a mask
volatile uint8_t tx_buffer[kTxSize];
volatile uint8_t tx_head;
volatile uint8_t tx_tail;

}  // namespace

void board::serial_init() {
  // U2X mode: 16 MHz / (8 * (16 + 1)) = 117,647 baud, 2.1 % off 115200 (as on every UNO).
  UCSR0A = _BV(U2X0);
  const uint16_t ubrr = F_CPU / (8UL * proto::kBaudRate) - 1;
  UBRR0H = static_cast<uint8_t>(ubrr >> 8);
  UBRR0L = static_cast<uint8_t>(ubrr);
  UCSR0B = _BV(RXEN0) | _BV(TXEN0) | _BV(RXCIE0);
  UCSR0C = _BV(UCSZ01) | _BV(UCSZ00);
}

void hal::serial_write(const char* data, uint8_t len) {
  for (uint8_t i = 0; i < len; ++i) {
    const uint8_t next = (tx_head + 1) & (kTxSize - 1);
    while (next == tx_tail) {
    }
    tx_buffer[tx_head] = static_cast<uint8_t>(data[i]);
    tx_head = next;
    UCSR0B |= _BV(UDRIE0);
  }
}

ISR(USART_RX_vect) {
  const uint8_t c = UDR0;  // reading clears the request, so interrupts may nest from here on
  sei();                   // the step timer must not wait for the queue
  firmware::on_serial_byte(c);
}

ISR(USART_UDRE_vect) {
  if (tx_tail == tx_head) {  // serial_write's read-modify-write may re-enable it when empty
    UCSR0B &= ~_BV(UDRIE0);
    return;
  }
  UDR0 = tx_buffer[tx_tail];
  tx_tail = (tx_tail + 1) & (kTxSize - 1);
  if (tx_tail == tx_head) UCSR0B &= ~_BV(UDRIE0);
}
