#include "fake_hal.h"

#include "hal.h"

namespace {
std::string output;
uint32_t now_ms = 0;
}  // namespace

void hal::serial_write(const char* data, uint8_t len) { output.append(data, len); }
uint32_t hal::millis() { return now_ms; }

std::string fake_hal::take_output() {
  std::string out;
  out.swap(output);
  return out;
}

void fake_hal::set_millis(uint32_t ms) { now_ms = ms; }
