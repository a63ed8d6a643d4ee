// What the recorded outputs mean for the motor: the stepper's position decoded from the coil
// patterns, and the duty cycle of the ENA/ENB PWM.
#pragma once

#include <stdint.h>

#include <vector>

#include "simavr/simulated_board.h"

namespace avrsim {

// Decodes IN1..IN4 (coil A on IN1/IN2, coil B on IN3/IN4, as the L298N wires them) into the
// electrical phase, one of eight half-step positions; both coils off has no phase. Counts
// every phase change as one step, in whichever sequence (wave, full or half step) it comes.
class StepCounter {
 public:
  struct Step {
    uint64_t cycle;
    int8_t half_steps;  // +-1 (half-step sequence) or +-2 (full step)
  };

  // Feed with SimulatedBoard::on_coils.
  void on_coils(uint64_t cycle, uint8_t coils);
  // Signed electrical position in half-steps since the start (forward: coil A leads B).
  int64_t position_half_steps() const { return position_; }
  const std::vector<Step>& steps() const { return steps_; }
  // Phase jumps of three or four half-steps: a step the motor cannot follow (lost position).
  uint32_t bad_transitions() const { return bad_; }
  void clear();

 private:
  int8_t phase_ = -1;  // 0..7, -1 before the first energised pattern
  int64_t position_ = 0;
  uint32_t bad_ = 0;
  std::vector<Step> steps_;
};

// Fraction of time one output was high, from its edges.
class DutyMeter {
 public:
  explicit DutyMeter(Output pin) : pin_(pin) {}
  // Feed with SimulatedBoard::on_edge.
  void on_edge(const PinEdge& edge);
  // Starts a new window at `cycle`, with the pin's level at that moment.
  void restart(uint64_t cycle, bool level);
  // High-time fraction from the window's start to `cycle`.
  double duty(uint64_t cycle) const;
  uint64_t edges() const { return edges_; }

 private:
  Output pin_;
  uint64_t window_start_ = 0;
  uint64_t last_change_ = 0;
  bool level_ = false;
  uint64_t high_cycles_ = 0;
  uint64_t edges_ = 0;
};

// Peak-to-peak spread (max - min) of the intervals between consecutive steps with index in
// [first, last); 0 when fewer than two intervals.
uint64_t interval_jitter(const std::vector<StepCounter::Step>& steps, size_t first, size_t last);

}  // namespace avrsim
