// hal.h implemented on simulated time, and the discrete-event loop that drives the host-built
// firmware core: step timer events, received bytes at the baud rate, and the main loop's poll().
#include <algorithm>
#include <array>
#include <cstring>
#include <deque>
#include <limits>
#include <stdexcept>
#include <vector>

#include "firmware.h"
#include "hal.h"
#include "sim/simulator_chip.h"

namespace sim {
namespace {

constexpr uint64_t kPollCycles = kCpuHz / 20000;           // the main loop comes round every 50 µs
constexpr uint64_t kWatchdogCycles = kCpuHz / 1000 * 250;  // about 250 ms
constexpr uint64_t kNever = std::numeric_limits<uint64_t>::max();

// Thrown by hal::restart() and caught by the loop: the host's stand-in for a chip reset.
struct ChipRestart {
  bool watchdog;
};

class HostCoreChip;
HostCoreChip* current = nullptr;  // the core is global, so is its chip

class HostCoreChip : public Chip {
 public:
  explicit HostCoreChip(Platter& platter) : platter_(platter) {
    if (current != nullptr)
      throw std::runtime_error("only one simulated firmware core per process");
    current = this;
    eeprom_.fill(0xff);
    boot(false);
  }
  ~HostCoreChip() override { current = nullptr; }

  void run_to(uint64_t end) override {
    for (;;) {
      const uint64_t rx_at = rx_.empty() ? kNever : rx_.front().cycle;
      const uint64_t next = std::min({next_poll_, timer_at_, rx_at});
      if (next > end) break;
      now_ = next;
      platter_.advance_to(now_);
      try {
        if (next == timer_at_) {
          fire_timer();
        } else if (next == rx_at) {
          const uint8_t byte = rx_.front().byte;
          rx_.pop_front();
          firmware::on_serial_byte(byte);
        } else {
          next_poll_ = now_ + kPollCycles;
          firmware::poll();
          if (watchdog_on_ && now_ - last_kick_ > kWatchdogCycles) boot(true);
        }
      } catch (const ChipRestart& restart) {
        boot(restart.watchdog);
      }
    }
    now_ = end;
    platter_.advance_to(end);
  }

  void receive(uint8_t byte) override {
    rx_free_at_ = std::max(rx_free_at_, now_) + kByteCycles;
    rx_.push_back({rx_free_at_, byte});
  }
  void reset() override { boot(false); }
  void set_pot(uint16_t value) override { pot_ = value > 1023 ? 1023 : value; }
  void set_estop(bool pressed) override { estop_ = pressed; }
  std::vector<uint8_t> eeprom() const override { return {eeprom_.begin(), eeprom_.end()}; }
  void load_eeprom(const std::vector<uint8_t>& bytes) override {
    if (bytes.size() != eeprom_.size())
      throw std::invalid_argument("an EEPROM image must have 1024 bytes");
    std::copy(bytes.begin(), bytes.end(), eeprom_.begin());
  }
  uint32_t resets() const override { return resets_; }

  // The hal.h calls, on the chip's state.
  void serial_write(const char* data, uint8_t len) {
    for (uint8_t i = 0; i < len; ++i) {
      tx_free_at_ = std::max(tx_free_at_, now_) + kByteCycles;
      tx_.push_back({tx_free_at_, static_cast<uint8_t>(data[i])});
    }
  }
  uint32_t millis() const { return static_cast<uint32_t>(now_ / (kCpuHz / 1000)); }
  void set_bridge(uint8_t in) { platter_.set_bridge(now_, in); }
  void set_duty(uint8_t a, uint8_t b) { platter_.set_duty(now_, a, b); }
  void timer_start(uint32_t cycles) {
    timer_at_ = now_ + (cycles == 0 ? 1 : cycles);
    ++timer_generation_;
  }
  void timer_stop() {
    timer_at_ = kNever;
    ++timer_generation_;
  }
  bool home() const { return platter_.home_active(); }
  bool estop() const { return estop_; }
  int32_t encoder() const { return platter_.encoder_count(); }
  uint16_t pot() const { return pot_; }
  uint8_t* eeprom_at(uint16_t address, uint16_t length) {
    if (uint32_t{address} + length > eeprom_.size())
      throw std::out_of_range("EEPROM address out of range");
    return eeprom_.data() + address;
  }
  void kick() {
    watchdog_on_ = true;
    last_kick_ = now_;
  }
  bool was_watchdog() const { return was_watchdog_; }

 private:
  // The step timer's event: the interval it returns re-arms it, unless the core re-armed or
  // stopped the timer itself meanwhile.
  void fire_timer() {
    const uint64_t generation = ++timer_generation_;
    timer_at_ = kNever;
    const uint32_t interval = firmware::on_step_timer();
    if (timer_generation_ == generation && interval != 0) timer_at_ = now_ + interval;
  }

  // Reset: outputs off, timer stopped, bytes in flight lost; RAM is the core's to reinitialise
  // in setup(), EEPROM stays.
  void boot(bool watchdog) {
    if (booted_) ++resets_;
    booted_ = true;
    was_watchdog_ = watchdog;
    watchdog_on_ = false;
    timer_at_ = kNever;
    ++timer_generation_;
    rx_.clear();
    tx_.clear();  // bytes still in the UART are lost: only the new life's @boot goes out
    tx_free_at_ = now_;
    platter_.set_bridge(now_, 0);
    platter_.set_duty(now_, 0, 0);
    next_poll_ = now_ + kPollCycles;
    try {
      firmware::setup();
    } catch (const ChipRestart&) {
      throw std::runtime_error("the firmware core restarted inside setup()");
    }
  }

  Platter& platter_;
  uint64_t now_ = 0, next_poll_ = 0, timer_at_ = kNever;
  uint64_t timer_generation_ = 0;
  uint64_t rx_free_at_ = 0, tx_free_at_ = 0;
  std::deque<TimedByte> rx_;
  std::array<uint8_t, kEepromBytes> eeprom_{};
  uint16_t pot_ = 512;
  bool estop_ = false;
  bool booted_ = false, watchdog_on_ = false, was_watchdog_ = false;
  uint64_t last_kick_ = 0;
  uint32_t resets_ = 0;
};

HostCoreChip& chip() {
  if (current == nullptr)
    throw std::logic_error("the firmware core called hal without a simulated chip");
  return *current;
}

}  // namespace

std::unique_ptr<Chip> make_host_core_chip(Platter& platter) {
  return std::make_unique<HostCoreChip>(platter);
}

}  // namespace sim

namespace hal {

void serial_write(const char* data, uint8_t len) {
  sim::chip().serial_write(data, len);
}
uint32_t millis() {
  return sim::chip().millis();
}
void set_bridge_inputs(uint8_t in1_to_in4) {
  sim::chip().set_bridge(in1_to_in4);
}
void set_enable_duty(uint8_t ena, uint8_t enb) {
  sim::chip().set_duty(ena, enb);
}
void step_timer_start(uint32_t cycles) {
  sim::chip().timer_start(cycles);
}
void step_timer_stop() {
  sim::chip().timer_stop();
}
bool home_active() {
  return sim::chip().home();
}
bool estop_active() {
  return sim::chip().estop();
}
int32_t encoder_count() {
  return sim::chip().encoder();
}
uint16_t read_pot() {
  return sim::chip().pot();
}
void eeprom_read(uint16_t address, void* data, uint16_t length) {
  std::memcpy(data, sim::chip().eeprom_at(address, length), length);
}
void eeprom_write(uint16_t address, const void* data, uint16_t length) {
  std::memcpy(sim::chip().eeprom_at(address, length), data, length);
}
void watchdog_kick() {
  sim::chip().kick();
}
bool reset_was_watchdog() {
  return sim::chip().was_watchdog();
}
void restart() {
  throw sim::ChipRestart{false};
}
void set_led(bool on) {
  (void)on;
}  // the simulator shows nothing of the LED
// The simulator calls the core from one thread, so nothing can interrupt the main loop.
uint8_t irq_save() {
  return 0;
}
void irq_restore(uint8_t) {}

}  // namespace hal
