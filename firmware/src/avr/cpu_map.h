// Every pin of the ATmega328P (Arduino UNO) that the firmware uses, in one place.
// mechanics/ wiring documents cite this file; a test checks that they agree.
#pragma once

#include <avr/io.h>

// L298N bridge inputs IN1..IN4 on A1..A4 (PC1..PC4): one port write changes all four coils at
// once, and PORTC carries no PWM pin (simavr forces PWM pins on a written port to the latch).
#define COIL_DDR DDRC
#define COIL_PORT PORTC
#define COIL_SHIFT 1
#define COIL_MASK (0x0F << COIL_SHIFT)

// L298N ENA on D11 (OC2A) and ENB on D3 (OC2B): Timer2 hardware PWM.
// At duty 0 and 255 the pins are plain outputs (PORTB/PORTD bits), written only then.
#define ENA_DDR DDRB
#define ENA_PORT PORTB
#define ENA_BIT PB3
#define ENB_DDR DDRD
#define ENB_PORT PORTD
#define ENB_BIT PD3

// Potentiometer wiper on A0 (ADC0) for manual speed.
#define POT_ADC_CHANNEL 0

// Quadrature encoder A on D2 (INT0), B on D4 (PCINT20).
#define ENC_A_BIT PD2
#define ENC_B_BIT PD4
// Home switch / platter index on D5 (PCINT21), e-stop on D6 (PCINT22): both active low with
// pull-ups.
#define HOME_BIT PD5
#define ESTOP_BIT PD6
#define INPUT_PIN PIND
#define INPUT_PORT PORTD

// Status LED on D13 (PB5).
#define LED_DDR DDRB
#define LED_PORT PORTB
#define LED_BIT PB5
