/* A small AVR program that does, on the pins the turntable firmware uses, what the harness
 * must see right: Timer2 PWM on ENA (OC2A) and ENB (OC2B) while PORTD is rewritten all the
 * time, eight half-steps on IN1..IN4 (PC1..PC4), the UART at 115200 (U2X), and a watchdog
 * that it kicks, so that SimulatedBoard::hang() must end in a watchdog reset. */
#include <avr/io.h>
#include <avr/wdt.h>
#include <util/delay.h>

static void put(char c) {
  while (!(UCSR0A & _BV(UDRE0))) {
  }
  UDR0 = c;
}

static void put_hex(uint8_t v) {
  static const char digits[] = "0123456789ABCDEF";
  put(digits[v >> 4]);
  put(digits[v & 0x0F]);
}

int main(void) {
  const uint8_t mcusr = MCUSR;
  MCUSR = 0;
  wdt_enable(WDTO_250MS);

  UCSR0A = _BV(U2X0);
  UBRR0 = 16;
  UCSR0B = _BV(TXEN0) | _BV(RXEN0);
  UCSR0C = _BV(UCSZ01) | _BV(UCSZ00);
  put('@');
  put('p');
  put(' ');
  put('m');
  put('c');
  put('u');
  put('s');
  put('r');
  put('=');
  put_hex(mcusr);
  put('\n');

  /* Fast PWM, non-inverting: ENA 64/256, ENB 192/256. */
  DDRB |= _BV(PB3) | _BV(PB5);
  DDRD |= _BV(PD3) | _BV(PD7);
  TCCR2A = _BV(COM2A1) | _BV(COM2B1) | _BV(WGM21) | _BV(WGM20);
  TCCR2B = _BV(CS21);
  OCR2A = 63;
  OCR2B = 191;

  static const uint8_t half_steps[8] = {0x1, 0x5, 0x4, 0x6, 0x2, 0xA, 0x8, 0x9};
  DDRC |= 0x1E;
  for (uint8_t i = 0; i <= 8; ++i) {
    PORTC = (uint8_t)(half_steps[i & 7] << 1);
    _delay_us(500);
  }
  for (;;) {
    wdt_reset();
    PORTD ^= _BV(PD7); /* a write to PORTD, which simavr also applies to the OC2B pin */
    if (UCSR0A & _BV(RXC0)) put((char)UDR0);
  }
}
