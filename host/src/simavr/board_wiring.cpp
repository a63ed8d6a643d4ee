// What the harness connects to the chip: the UART output, the L298N outputs (coils on PORTC,
// ENA/ENB from the port latch or Timer2's compare outputs, the LED) and the driven inputs.
#include <avr_adc.h>
#include <avr_extint.h>
#include <avr_ioport.h>
#include <avr_timer.h>
#include <avr_uart.h>
#include <sim_avr.h>

#include <algorithm>
#include <stdexcept>

#include "simavr/atmega328p.h"
#include "simavr/simulated_board.h"

namespace avrsim {

using namespace chip;

const char* output_name(Output pin) {
  static const char* const names[kOutputCount] = {"IN1", "IN2", "IN3", "IN4", "ENA", "ENB", "LED"};
  return names[static_cast<int>(pin)];
}

void SimulatedBoard::install_hooks() {
  avr_->custom.data = this;
  core_reset_ = avr_->reset;
  avr_->reset = on_core_reset;

  uint32_t uart_flags = 0;  // no stdio echo, no usleep when the firmware polls UCSR0A
  avr_ioctl(avr_, AVR_IOCTL_UART_SET_FLAGS('0'), &uart_flags);
  avr_irq_register_notify(
      avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT),
      [](avr_irq_t*, uint32_t value, void* param) {
        SimulatedBoard* self = board_of(param);
        const uint64_t start = std::max<uint64_t>(self->avr_->cycle, self->tx_wire_free_at_);
        self->tx_wire_free_at_ = start + self->uart_byte_cycles();
        ++self->events_;
        for (auto& listener : self->uart_output_) {
          listener(self->tx_wire_free_at_, static_cast<uint8_t>(value));
        }
      },
      this);

  // Coils: the whole PORTC register, so that one write of four bits is one change.
  avr_irq_register_notify(
      avr_io_getirq(avr_, AVR_IOCTL_IOPORT_GETIRQ('C'), IOPORT_IRQ_REG_PORT),
      [](avr_irq_t*, uint32_t value, void* param) {
        board_of(param)->set_coils(static_cast<uint8_t>((value >> kCoilShift) & 0x0F));
      },
      this);
  // ENA and ENB follow the port latch only while Timer2 has them disconnected; simavr also
  // pushes the latch onto a connected pin whenever the port is written, which is ignored here.
  avr_irq_register_notify(
      avr_io_getirq(avr_, AVR_IOCTL_IOPORT_GETIRQ('B'), IOPORT_IRQ_REG_PORT),
      [](avr_irq_t*, uint32_t value, void* param) {
        SimulatedBoard* self = board_of(param);
        self->set_output(Output::kLed, (value >> kLedPortBBit) & 1);
        if ((self->avr_->data[kTccr2a] & kCom2aMask) == 0) {
          self->set_output(Output::kEna, (value >> kEnaPortBBit) & 1);
        }
      },
      this);
  avr_irq_register_notify(
      avr_io_getirq(avr_, AVR_IOCTL_IOPORT_GETIRQ('D'), IOPORT_IRQ_REG_PORT),
      [](avr_irq_t*, uint32_t value, void* param) {
        SimulatedBoard* self = board_of(param);
        if ((self->avr_->data[kTccr2a] & kCom2bMask) == 0) {
          self->set_output(Output::kEnb, (value >> kEnbPortDBit) & 1);
        }
      },
      this);
  avr_irq_register_notify(
      avr_io_getirq(avr_, AVR_IOCTL_TIMER_GETIRQ('2'), TIMER_IRQ_OUT_COMP + AVR_TIMER_COMPA),
      [](avr_irq_t*, uint32_t value, void* param) {
        board_of(param)->set_output(Output::kEna, (value & 0xFF) != 0);
      },
      this);
  avr_irq_register_notify(
      avr_io_getirq(avr_, AVR_IOCTL_TIMER_GETIRQ('2'), TIMER_IRQ_OUT_COMP + AVR_TIMER_COMPB),
      [](avr_irq_t*, uint32_t value, void* param) {
        board_of(param)->set_output(Output::kEnb, (value & 0xFF) != 0);
      },
      this);

  // INT0 and INT1 sense a low level after every reset, until the firmware chooses any change.
  // With strict level triggering libsimavr polls a low pin every cycle and goes on raising INT0
  // after the mode changed: an encoder resting with A low at power-on (the pull-ups the firmware
  // turns on before EICRA make simavr notify the pin) stalled the firmware in an interrupt storm
  // before its @boot. This firmware never uses level mode; without the strict poll a low level
  // interrupts once, on its falling edge.
  avr_extint_set_strict_lvl_trig(avr_, 0, 0);
  avr_extint_set_strict_lvl_trig(avr_, 1, 0);

  avr_ioport_external_t pull{};
  pull.name = 'D';
  pull.mask = kInputMask;
  pull.value = inputs_port_d_;
  avr_ioctl(avr_, AVR_IOCTL_IOPORT_SET_EXTERNAL('D'), &pull);
  apply_inputs(kInputMask);
}

// When Timer2 lets go of OC2A or OC2B, the pin shows its port latch again.
void SimulatedBoard::follow_timer2_outputs() {
  tccr2a_ = avr_->data[kTccr2a];
  if ((tccr2a_ & kCom2aMask) == 0)
    set_output(Output::kEna, (avr_->data[kPortb] >> kEnaPortBBit) & 1);
  if ((tccr2a_ & kCom2bMask) == 0)
    set_output(Output::kEnb, (avr_->data[kPortd] >> kEnbPortDBit) & 1);
}

void SimulatedBoard::set_output(Output pin, bool level) {
  bool& current = levels_[static_cast<int>(pin)];
  if (current == level) return;
  current = level;
  ++events_;
  const PinEdge edge{avr_->cycle, pin, level};
  for (auto& listener : edge_) listener(edge);
}

void SimulatedBoard::set_coils(uint8_t coils) {
  if (coils == this->coils()) return;
  for (int i = 0; i < 4; ++i) set_output(static_cast<Output>(i), (coils >> i) & 1);
  for (auto& listener : coil_) listener(avr_->cycle, coils);
}

uint8_t SimulatedBoard::coils() const {
  uint8_t bits = 0;
  for (int i = 0; i < 4; ++i) bits |= static_cast<uint8_t>(levels_[i] << i);
  return bits;
}

void SimulatedBoard::set_input(Input input, bool level) {
  const uint8_t bit = static_cast<uint8_t>(1u << kInputBits[static_cast<int>(input)]);
  if (((inputs_port_d_ & bit) != 0) == level) return;
  inputs_port_d_ = static_cast<uint8_t>(level ? (inputs_port_d_ | bit) : (inputs_port_d_ & ~bit));
  avr_ioport_external_t pull{};
  pull.name = 'D';
  pull.mask = kInputMask;
  pull.value = inputs_port_d_;
  avr_ioctl(avr_, AVR_IOCTL_IOPORT_SET_EXTERNAL('D'), &pull);
  apply_inputs(bit);
}

bool SimulatedBoard::input(Input input) const {
  return (inputs_port_d_ >> kInputBits[static_cast<int>(input)]) & 1;
}

// Drives the IRQs of the input pins in `bits`: each sets its PIN bit and raises pin-change and
// INT0 interrupts.
void SimulatedBoard::apply_inputs(uint8_t bits) {
  for (uint8_t bit : kInputBits) {
    if ((bits & (1u << bit)) == 0) continue;
    avr_raise_irq(avr_io_getirq(avr_, AVR_IOCTL_IOPORT_GETIRQ('D'), bit),
                  (inputs_port_d_ >> bit) & 1);
  }
}

void SimulatedBoard::set_adc_millivolts(uint8_t channel, uint32_t millivolts) {
  if (channel > 7) throw std::invalid_argument("the ATmega328P has ADC channels 0..7");
  avr_raise_irq(avr_io_getirq(avr_, AVR_IOCTL_ADC_GETIRQ, ADC_IRQ_ADC0 + channel), millivolts);
}

}  // namespace avrsim
