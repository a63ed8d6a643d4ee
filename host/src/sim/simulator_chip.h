// The board's microcontroller as the simulator drives it: the host-built firmware core on the
// simulated HAL (sim_hal.cpp) or the real .elf in simavr (simulator_avr.cpp). Either one runs on
// the simulator's thread, moves the platter with its L298N outputs and reads its switches.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "sim/platter_physics.h"

namespace sim {

constexpr size_t kEepromBytes = 1024;  // the ATmega328P's

// Cycles one byte takes on the wire at 115200 baud, 8N1 (ten bits).
constexpr uint64_t kByteCycles = kCpuHz * 10ull / 115200;

struct TimedByte {
  uint64_t cycle;  // when the byte has fully arrived at the other end
  uint8_t byte;
};

class Chip {
 public:
  virtual ~Chip() = default;
  // Runs the chip (and the platter with it) up to `cycle`.
  virtual void run_to(uint64_t cycle) = 0;
  // A byte from the host enters the receive line, after those before it, at the baud rate.
  virtual void receive(uint8_t byte) = 0;
  // Pulses the RESET pin: the firmware starts again (and sends `@boot`).
  virtual void reset() = 0;
  // The potentiometer on A0, 0..1023.
  virtual void set_pot(uint16_t value) = 0;
  // The e-stop button (D6, active low): true while it is pressed.
  virtual void set_estop(bool pressed) = 0;
  // The EEPROM's kEepromBytes bytes; loading replaces them all, as a programmer would.
  virtual std::vector<uint8_t> eeprom() const = 0;
  virtual void load_eeprom(const std::vector<uint8_t>& bytes) = 0;
  // Resets so far, of any cause (power-on not counted).
  virtual uint32_t resets() const = 0;
  // Bytes the chip has sent; the simulator takes them once their cycle has come.
  std::deque<TimedByte>& transmitted() { return tx_; }

 protected:
  std::deque<TimedByte> tx_;
};

// The firmware core built for the host (library firmware_core); one per process, as the core's
// state is global. Powers on at cycle 0.
std::unique_ptr<Chip> make_host_core_chip(Platter& platter);
// The real firmware image in simavr (SCANNER_HAVE_SIMAVR); throws std::runtime_error when the
// .elf cannot be loaded or scanhost was built without libsimavr.
std::unique_ptr<Chip> make_avr_chip(const std::string& elf_path, Platter& platter);

}  // namespace sim
