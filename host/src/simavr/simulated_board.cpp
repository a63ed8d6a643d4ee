#include "simavr/simulated_board.h"

#include <avr_eeprom.h>
#include <avr_ioport.h>
#include <avr_uart.h>
#include <sim_avr.h>
#include <sim_elf.h>

#include <algorithm>
#include <chrono>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "simavr/atmega328p.h"

namespace avrsim {

using namespace chip;

namespace {

constexpr uint64_t kSliceCycles = 4096;  // between UART feeding, pacing and run_until checks

// simavr's messages: errors and warnings go to stderr, traces and UART echo are dropped.
void log_to_stderr(avr_t*, const int level, const char* format, va_list args) {
  if (level > LOG_WARNING || level == LOG_OUTPUT) return;
  std::fputs("simavr: ", stderr);
  std::vfprintf(stderr, format, args);
}

// The harness paces time itself, so the core must not sleep when the firmware does.
void no_sleep(avr_t*, avr_cycle_count_t) {}

int64_t monotonic_ns() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<int64_t>(now.tv_sec) * 1000000000 + now.tv_nsec;
}

void free_firmware(elf_firmware_t* f) {
  std::free(f->flash);
  std::free(f->eeprom);
  std::free(f->fuse);
  std::free(f->lockbits);
  for (uint32_t i = 0; i < f->symbolcount; ++i) std::free(f->symbol[i]);
  std::free(f->symbol);
}

}  // namespace

// LeakSanitizer reads this hook: avr_terminate() does not free the IRQ tables that libsimavr
// allocates, a leak of the library (one per board) and not of the harness.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libsimavr.so\n";
}

const char* reset_cause_name(ResetCause cause) {
  switch (cause) {
    case ResetCause::kPowerOn:
      return "power-on";
    case ResetCause::kExternal:
      return "external";
    case ResetCause::kWatchdog:
      return "watchdog";
  }
  return "?";
}

SimulatedBoard::SimulatedBoard(const std::string& elf_path) : inputs_port_d_(kInputMask) {
  if (!std::ifstream(elf_path).good()) {
    throw std::runtime_error("cannot read firmware image '" + elf_path + "'");
  }
  avr_global_logger_set(log_to_stderr);
  elf_firmware_t firmware{};
  if (elf_read_firmware(elf_path.c_str(), &firmware) != 0 || firmware.flashsize == 0) {
    free_firmware(&firmware);
    throw std::runtime_error("'" + elf_path + "' is not an AVR ELF image with code");
  }
  // The last flash word is kept free for hang().
  if (firmware.flashsize + firmware.flashbase > kFlashBytes - 2) {
    free_firmware(&firmware);
    throw std::runtime_error("'" + elf_path + "' does not fit the ATmega328P's flash");
  }
  avr_ = avr_make_mcu_by_name("atmega328p");
  if (!avr_) {
    free_firmware(&firmware);
    throw std::runtime_error("this libsimavr has no atmega328p core");
  }
  avr_init(avr_);
  avr_->log = LOG_WARNING;
  avr_->frequency = kCpuHz;
  avr_->vcc = avr_->avcc = avr_->aref = 5000;
  firmware.frequency = kCpuHz;  // the image has no .mmcu section; the UNO's crystal
  avr_load_firmware(avr_, &firmware);
  free_firmware(&firmware);
  avr_->sleep = no_sleep;
  install_hooks();
}

SimulatedBoard::~SimulatedBoard() {
  if (!avr_) return;
  avr_terminate(avr_);
  std::free(avr_);
}

void SimulatedBoard::on_core_reset(avr_t* avr) {
  SimulatedBoard* self = board_of(avr->custom.data);
  if (self->core_reset_) self->core_reset_(avr);
  self->after_reset();
}

// Runs inside avr_reset(), after the I/O registers were cleared and before the peripherals reset.
void SimulatedBoard::after_reset() {
  ++reset_count_;
  ++events_;
  last_reset_cause_ = external_reset_pending_ ? ResetCause::kExternal : ResetCause::kWatchdog;
  // The pins float during reset: the L298N sees its inputs low.
  set_coils(0);
  for (Output pin : {Output::kEna, Output::kEnb, Output::kLed}) set_output(pin, false);
  // simavr's port IRQs remember the old latch and would swallow the firmware's first write.
  for (char port : {'B', 'C', 'D'}) {
    avr_io_getirq(avr_, AVR_IOCTL_IOPORT_GETIRQ(port), IOPORT_IRQ_REG_PORT)->value = 0;
  }
  // Clearing the registers also cleared PIND; the switches and encoder still drive it.
  avr_->data[kPind] = inputs_port_d_ & kInputMask;
  rx_wire_free_at_ = tx_wire_free_at_ = avr_->cycle;
  tccr2a_ = 0;
  for (auto& listener : reset_) listener(avr_->cycle, last_reset_cause_);
}

uint64_t SimulatedBoard::cycle() const {
  return avr_->cycle;
}

void SimulatedBoard::set_realtime(bool on) {
  realtime_ = on;
  realtime_start_cycle_ = avr_->cycle;
  realtime_start_ns_ = monotonic_ns();
}

bool SimulatedBoard::run_for(uint64_t cycles) {
  run_until([] { return false; }, cycles);
  return stop_reason_.empty();
}

bool SimulatedBoard::run_until(const std::function<bool()>& done, uint64_t max_cycles) {
  const uint64_t end = avr_->cycle + max_cycles;
  if (done()) return true;
  while (avr_->cycle < end) {
    feed_uart();
    const uint64_t slice_end = std::min(end, avr_->cycle + kSliceCycles);
    uint64_t seen = events_;
    while (avr_->cycle < slice_end) {
      const int state = avr_run(avr_);
      if (state == cpu_Done || state == cpu_Crashed) {
        stop_reason_ = state == cpu_Done ? "the CPU went to sleep with interrupts disabled"
                                         : "the CPU crashed (bad instruction or jump)";
        return false;
      }
      if (avr_->data[kTccr2a] != tccr2a_) follow_timer2_outputs();
      if (events_ != seen) {
        seen = events_;
        if (done()) return true;
      }
    }
    pace();
    if (done()) return true;
  }
  return false;
}

void SimulatedBoard::pace() {
  if (!realtime_) return;
  const int64_t due_ns =
      realtime_start_ns_ +
      static_cast<int64_t>((avr_->cycle - realtime_start_cycle_) * 1000000000ULL / kCpuHz);
  const int64_t ahead_ns = due_ns - monotonic_ns();
  if (ahead_ns > 0) std::this_thread::sleep_for(std::chrono::nanoseconds(ahead_ns));
}

void SimulatedBoard::uart_send(std::string_view bytes) {
  uart_queue_.insert(uart_queue_.end(), bytes.begin(), bytes.end());
}

// Moves queued bytes into simavr's receive FIFO, which delivers them at the baud rate.
void SimulatedBoard::feed_uart() {
  if (uart_queue_.empty() || (avr_->data[kUcsr0b] & kRxen0) == 0) return;
  avr_irq_t* input = avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_INPUT);
  avr_irq_t* xoff = avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XOFF);
  while (!uart_queue_.empty() && xoff->value == 0) {
    const uint8_t byte = uart_queue_.front();
    uart_queue_.pop_front();
    const uint64_t start = std::max<uint64_t>(avr_->cycle, rx_wire_free_at_);
    rx_wire_free_at_ = start + uart_byte_cycles();
    avr_raise_irq(input, byte);
    for (auto& listener : uart_input_) listener(start, byte);
  }
}

uint32_t SimulatedBoard::uart_byte_cycles() const {
  const uint32_t ubrr = avr_->data[kUbrr0l] | ((avr_->data[kUbrr0h] & 0x0F) << 8);
  const uint32_t cycles_per_bit = (ubrr + 1) * ((avr_->data[kUcsr0a] & kU2x0) ? 8 : 16);
  return cycles_per_bit * 10;  // start, 8 data bits, stop (8N1, the protocol's framing)
}

void SimulatedBoard::reset() {
  external_reset_pending_ = true;
  avr_reset(avr_);
  external_reset_pending_ = false;
  avr_->data[kMcusr] |= kExtrf;
}

std::vector<uint8_t> SimulatedBoard::eeprom() const {
  avr_eeprom_desc_t desc{};
  desc.size = kEepromBytes;
  avr_ioctl(avr_, AVR_IOCTL_EEPROM_GET, &desc);  // points desc.ee at the core's EEPROM
  if (desc.ee == nullptr) throw std::runtime_error("libsimavr gave no EEPROM");
  return std::vector<uint8_t>(desc.ee, desc.ee + kEepromBytes);
}

void SimulatedBoard::set_eeprom(const std::vector<uint8_t>& bytes) {
  if (bytes.empty() || bytes.size() > kEepromBytes) {
    throw std::invalid_argument("an EEPROM image has 1 to " + std::to_string(kEepromBytes) +
                                " bytes");
  }
  std::vector<uint8_t> copy = bytes;
  avr_eeprom_desc_t desc{};
  desc.ee = copy.data();
  desc.size = static_cast<uint32_t>(copy.size());
  avr_ioctl(avr_, AVR_IOCTL_EEPROM_SET, &desc);
}

void SimulatedBoard::hang() {
  // `rjmp .` (0xCFFF) in the last flash word, above any image that fits (checked at load).
  const uint32_t address = avr_->flashend - 1;
  avr_->flash[address] = 0xFF;
  avr_->flash[address + 1] = 0xCF;
  avr_->pc = address;
  avr_->sreg[S_I] = 0;
  avr_->state = cpu_Running;
}

}  // namespace avrsim
