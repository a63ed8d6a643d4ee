#include "fake_hal.h"

#include <cmath>
#include <cstring>

#include "firmware.h"
#include "hal.h"

namespace {

constexpr uint32_t kCyclesPerMs = 16000;

struct State {
  std::string output;
  uint64_t cycle = 0;
  uint32_t millis_override = 0;
  bool override_millis = false;
  bool armed = false;
  uint64_t next_event = 0;
  std::vector<fake_hal::StepEvent> steps;
  uint8_t bridge = 0, ena = 0, enb = 0;
  bool led = false, home = false, estop = false, was_watchdog = false;
  uint16_t pot = 0;
  double encoder = 0;
  uint32_t kicks = 0;
  bool eeprom_broken = false;
  bool driven = false;
  bool dc_model = false, dc_stalled = false;
  double dc_full = 2000, dc_speed = 0;
  int32_t dc_index = 0;
};

State s;
uint8_t eeprom_bytes[1024];

// Advances the DC model by dt seconds.
void dc_step(double dt) {
  if (!s.dc_model) return;
  double drive = 0;
  if ((s.bridge & 0x3) == 0x1) drive = s.ena / 255.0;
  if ((s.bridge & 0x3) == 0x2) drive = -s.ena / 255.0;
  const bool braked = (s.bridge & 0x3) == 0x3;
  const double want = s.dc_stalled ? 0 : drive * s.dc_full;
  const double lag = braked ? 0.005 : 0.02;
  s.dc_speed += (want - s.dc_speed) * (dt / lag > 1 ? 1 : dt / lag);
  if (s.dc_stalled) s.dc_speed = 0;
  const double before = s.encoder;
  s.encoder += s.dc_speed * dt;
  if (s.dc_index > 0) {
    // The index is active for a short arc after each whole number of index periods.
    const double phase = std::fmod(std::fabs(s.encoder), s.dc_index);
    s.home = phase < s.dc_index * 0.02 && before != s.encoder;
  }
}

}  // namespace

void hal::serial_write(const char* data, uint8_t len) {
  s.output.append(data, len);
}
uint32_t hal::millis() {
  return s.override_millis ? s.millis_override : static_cast<uint32_t>(s.cycle / kCyclesPerMs);
}
void hal::set_bridge_inputs(uint8_t in) {
  s.bridge = in & 0x0F;
}
void hal::set_enable_duty(uint8_t a, uint8_t b) {
  s.ena = a;
  s.enb = b;
}
void hal::step_timer_start(uint32_t cycles) {
  s.armed = true;
  s.next_event = s.cycle + cycles;
}
void hal::step_timer_stop() {
  s.armed = false;
}
bool hal::home_active() {
  return s.home;
}
bool hal::estop_active() {
  return s.estop;
}
int32_t hal::encoder_count() {
  return static_cast<int32_t>(std::floor(s.encoder));
}
uint16_t hal::read_pot() {
  return s.pot;
}
void hal::eeprom_read(uint16_t address, void* data, uint16_t length) {
  std::memcpy(data, eeprom_bytes + address, length);
}
void hal::eeprom_write(uint16_t address, const void* data, uint16_t length) {
  if (!s.eeprom_broken) std::memcpy(eeprom_bytes + address, data, length);
}
void hal::watchdog_kick() {
  ++s.kicks;
}
bool hal::reset_was_watchdog() {
  return s.was_watchdog;
}
void hal::restart() {
  throw fake_hal::Restarted{};
}
void hal::set_led(bool on) {
  s.led = on;
}
uint8_t hal::irq_save() {
  return 0;
}
void hal::irq_restore(uint8_t) {}

namespace fake_hal {

void reset(bool keep_eeprom) {
  s = State{};
  if (!keep_eeprom) std::memset(eeprom_bytes, 0xFF, sizeof eeprom_bytes);
}

std::string take_output() {
  std::string out;
  out.swap(s.output);
  return out;
}

void set_millis(uint32_t ms) {
  s.override_millis = true;
  s.millis_override = ms;
}

void advance_ms(uint32_t ms, uint32_t poll_us) {
  s.override_millis = false;
  const uint64_t poll_cycles = poll_us * 16ULL;
  const uint64_t end = s.cycle + ms * static_cast<uint64_t>(kCyclesPerMs);
  while (s.cycle < end) {
    const uint64_t slice_end = s.cycle + poll_cycles < end ? s.cycle + poll_cycles : end;
    while (s.armed && s.next_event <= slice_end) {
      s.cycle = s.next_event;
      const uint32_t next = firmware::on_step_timer();
      s.steps.push_back(StepEvent{s.cycle, s.bridge});
      if (next == 0) {
        s.armed = false;
      } else {
        s.next_event += next;
      }
    }
    dc_step(static_cast<double>(slice_end - s.cycle) / 16e6);
    s.cycle = slice_end;
    firmware::poll();
  }
}

uint64_t cycle() {
  return s.cycle;
}
std::vector<StepEvent> take_steps() {
  std::vector<StepEvent> out;
  out.swap(s.steps);
  return out;
}
bool step_timer_armed() {
  return s.armed;
}
uint8_t bridge_inputs() {
  return s.bridge;
}
uint8_t ena() {
  return s.ena;
}
uint8_t enb() {
  return s.enb;
}
bool led() {
  return s.led;
}
bool outputs_driven_since_last_check() {
  const bool d = s.driven;
  s.driven = false;
  return d;
}
void set_home(bool active) {
  s.home = active;
}
void set_estop(bool active) {
  s.estop = active;
}
void set_pot(uint16_t value) {
  s.pot = value;
}
void set_encoder(int32_t count) {
  s.encoder = count;
}
void set_watchdog_reset(bool was_watchdog) {
  s.was_watchdog = was_watchdog;
}
uint32_t watchdog_kicks() {
  return s.kicks;
}
uint8_t* eeprom() {
  return eeprom_bytes;
}
void break_eeprom() {
  s.eeprom_broken = true;
}
void set_dc_model(bool on, double full, int32_t index) {
  s.dc_model = on;
  s.dc_full = full;
  s.dc_index = index;
}
void set_dc_stalled(bool stalled) {
  s.dc_stalled = stalled;
}
double dc_speed() {
  return s.dc_speed;
}

}  // namespace fake_hal
