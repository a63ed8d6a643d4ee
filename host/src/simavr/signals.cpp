#include "simavr/signals.h"

#include <algorithm>

namespace avrsim {
namespace {

// Current through a coil from its two bridge inputs: +1, -1, or 0 (off or braked).
int coil_current(uint8_t coils, int first_bit) {
  return ((coils >> first_bit) & 1) - ((coils >> (first_bit + 1)) & 1);
}

// Half-step phase 0..7 of the two coil currents (45 degrees each), -1 when both are off.
int8_t phase_of(uint8_t coils) {
  static const int8_t table[3][3] = {
      // b = -1, 0, +1
      {5, 4, 3},   // a = -1
      {6, -1, 2},  // a = 0
      {7, 0, 1},   // a = +1
  };
  return table[coil_current(coils, 0) + 1][coil_current(coils, 2) + 1];
}

}  // namespace

void StepCounter::on_coils(uint64_t cycle, uint8_t coils) {
  const int8_t phase = phase_of(coils);
  if (phase < 0) return;  // de-energised: the rotor stays where it was
  if (phase_ >= 0 && phase != phase_) {
    int delta = (phase - phase_ + 8) % 8;  // 1..7
    if (delta > 4) delta -= 8;             // -3..4
    if (delta == 1 || delta == -1 || delta == 2 || delta == -2) {
      position_ += delta;
      steps_.push_back(Step{cycle, static_cast<int8_t>(delta)});
    } else {
      ++bad_;
    }
  }
  phase_ = phase;
}

void StepCounter::clear() {
  position_ = 0;
  bad_ = 0;
  steps_.clear();
}

void DutyMeter::on_edge(const PinEdge& edge) {
  if (edge.pin != pin_) return;
  if (level_) high_cycles_ += edge.cycle - last_change_;
  last_change_ = edge.cycle;
  level_ = edge.level;
  ++edges_;
}

void DutyMeter::restart(uint64_t cycle, bool level) {
  window_start_ = last_change_ = cycle;
  level_ = level;
  high_cycles_ = 0;
  edges_ = 0;
}

double DutyMeter::duty(uint64_t cycle) const {
  if (cycle <= window_start_) return level_ ? 1.0 : 0.0;
  const uint64_t high = high_cycles_ + (level_ ? cycle - last_change_ : 0);
  return static_cast<double>(high) / static_cast<double>(cycle - window_start_);
}

uint64_t interval_jitter(const std::vector<StepCounter::Step>& steps, size_t first, size_t last) {
  last = std::min(last, steps.size());
  if (last < first + 3) return 0;
  uint64_t lo = UINT64_MAX;
  uint64_t hi = 0;
  for (size_t i = first + 1; i < last; ++i) {
    const uint64_t interval = steps[i].cycle - steps[i - 1].cycle;
    lo = std::min(lo, interval);
    hi = std::max(hi, interval);
  }
  return hi - lo;
}

}  // namespace avrsim
