// UART0 at 115200 baud: the receive ISR hands every byte to the core at once (real-time bytes
// act there, the rest is queued); transmit from a ring buffer drained by the UDRE interrupt.
// UCSR0B is only ever written whole (never read-modify-write), so no writer undoes another.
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
// UCSR0B with receiver, transmitter and receive interrupt on; UDRIE0 is added while sending.
#define CONTROL_BITS ((1 << RXEN0) | (1 << TXEN0) | (1 << RXCIE0))
constexpr uint8_t kControl = CONTROL_BITS;
// Data-space addresses of UDR0 and UCSR0B for the stubs' lds/sts (ATmega328P datasheet).
#define UDR0_ADDRESS 0xC6
#define UCSR0B_ADDRESS 0xC1
// A constant expression as assembler text (the assembler evaluates it).
#define ASM_STR(x) #x
#define ASM_CONST(x) ASM_STR(x)

}  // namespace

void board::serial_init() {
  // U2X mode: 16 MHz / (8 * (16 + 1)) = 117,647 baud, 2.1 % off 115200 (as on every UNO).
  UCSR0A = _BV(U2X0);
  const uint16_t ubrr = F_CPU / (8UL * proto::kBaudRate) - 1;
  UBRR0H = static_cast<uint8_t>(ubrr >> 8);
  UBRR0L = static_cast<uint8_t>(ubrr);
  UCSR0B = kControl;
  UCSR0C = _BV(UCSZ01) | _BV(UCSZ00);
}

void hal::serial_write(const char* data, uint8_t len) {
  for (uint8_t i = 0; i < len; ++i) {
    const uint8_t next = (tx_head + 1) & (kTxSize - 1);
    while (next == tx_tail) {
    }
    tx_buffer[tx_head] = static_cast<uint8_t>(data[i]);
    tx_head = next;
    UCSR0B = kControl | _BV(UDRIE0);
  }
}

// The receive and transmit vectors are naked stubs: the step timer's compare must never wait
// for a whole C prologue (about 30 cycles, twice that in interval jitter). Each stub first
// makes its interrupt unable to fire again (reading UDR0 clears the receive request; a constant
// store masks UDRE without touching the flags), enables interrupts, and only then saves what a
// C call clobbers. Blocking time: about 14 cycles instead of 30 to 50.
#define SAVE_CALL_CLOBBERED                                                                \
  "push r0\n\tin r0, __SREG__\n\tpush r0\n\tpush r1\n\tclr r1\n\tpush r18\n\tpush r19\n\t" \
  "push r20\n\tpush r21\n\tpush r22\n\tpush r23\n\tpush r25\n\tpush r26\n\tpush r27\n\t"   \
  "push r30\n\tpush r31\n\t"
#define RESTORE_CALL_CLOBBERED                                                               \
  "pop r31\n\tpop r30\n\tpop r27\n\tpop r26\n\tpop r25\n\tpop r23\n\tpop r22\n\tpop r21\n\t" \
  "pop r20\n\tpop r19\n\tpop r18\n\tpop r1\n\tpop r0\n\tout __SREG__, r0\n\tpop r0\n\t"

// One received byte, with interrupts enabled (called from the stub).
extern "C" __attribute__((used)) void serial_rx_byte(uint8_t c) {
  firmware::on_serial_byte(c);
}

// The next byte to the transmitter, with UDRE masked and interrupts enabled.
extern "C" __attribute__((used)) void serial_tx_next() {
  if (tx_tail == tx_head) return;  // nothing left: UDRE stays masked
  UDR0 = tx_buffer[tx_tail];
  tx_tail = (tx_tail + 1) & (kTxSize - 1);
  if (tx_tail != tx_head) UCSR0B = kControl | _BV(UDRIE0);
}

ISR(USART_RX_vect, ISR_NAKED) {
  asm volatile("push r24\n\t"
               "lds r24, " ASM_CONST(UDR0_ADDRESS) "\n\t"
               "sei\n\t" SAVE_CALL_CLOBBERED
               "call serial_rx_byte\n\t" RESTORE_CALL_CLOBBERED
               "pop r24\n\t"
               "reti\n\t");
}

ISR(USART_UDRE_vect, ISR_NAKED) {
  asm volatile("push r24\n\t"
               "ldi r24, " ASM_CONST(CONTROL_BITS) "\n\t"
               "sts " ASM_CONST(UCSR0B_ADDRESS) ", r24\n\t"
               "sei\n\t" SAVE_CALL_CLOBBERED
               "call serial_tx_next\n\t" RESTORE_CALL_CLOBBERED
               "pop r24\n\t"
               "reti\n\t");
}
