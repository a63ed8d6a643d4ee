// The decoding of the L298N pins on synthetic patterns, without firmware: what every other
// test's step counts and duty cycles rest on.
#include <gtest/gtest.h>

#include "simavr/signals.h"

namespace {

using avrsim::DutyMeter;
using avrsim::Output;
using avrsim::PinEdge;
using avrsim::StepCounter;

// IN1..IN4 bits: coil A = IN1 - IN2, coil B = IN3 - IN4.
constexpr uint8_t kAp = 0b0001, kAn = 0b0010, kBp = 0b0100, kBn = 0b1000;
const uint8_t kHalf[8] = {kAp, kAp | kBp, kBp, kAn | kBp, kAn, kAn | kBn, kBn, kAp | kBn};

TEST(StepCounter, HalfStepSequenceCountsOneHalfStepEach) {
  StepCounter counter;
  for (int i = 0; i <= 16; ++i) counter.on_coils(100u * i, kHalf[i % 8]);
  EXPECT_EQ(counter.position_half_steps(), 16);
  EXPECT_EQ(counter.steps().size(), 16u);
  EXPECT_EQ(counter.steps().back().cycle, 1600u);
  for (int i = 16; i >= 0; --i) counter.on_coils(2000u + 100u * (16 - i), kHalf[i % 8]);
  EXPECT_EQ(counter.position_half_steps(), 0);
  EXPECT_EQ(counter.bad_transitions(), 0u);
}

TEST(StepCounter, FullAndWaveStepsCountTwoHalfSteps) {
  StepCounter full;
  for (int i = 0; i <= 8; ++i) full.on_coils(i, kHalf[(1 + 2 * i) % 8]);  // two coils on
  EXPECT_EQ(full.position_half_steps(), 16);
  EXPECT_EQ(full.steps().size(), 8u);
  StepCounter wave;
  for (int i = 0; i <= 8; ++i) wave.on_coils(i, kHalf[(8 - 2 * i % 8) % 8]);  // backwards
  EXPECT_EQ(wave.position_half_steps(), -16);
}

TEST(StepCounter, OffAndImpossibleJumpsAreNotSteps) {
  StepCounter counter;
  counter.on_coils(0, kAp);
  counter.on_coils(1, 0);    // outputs off: the rotor stays
  counter.on_coils(2, kAp);  // same phase again: no step
  EXPECT_EQ(counter.position_half_steps(), 0);
  counter.on_coils(3, kAn);  // 180 degrees electrical: the motor cannot follow
  EXPECT_EQ(counter.bad_transitions(), 1u);
  EXPECT_EQ(counter.position_half_steps(), 0);
  counter.on_coils(4, kAp | kAn);  // coil A braked (both high) and B off: no phase
  EXPECT_EQ(counter.steps().size(), 0u);
}

TEST(DutyMeter, MeasuresHighFractionOfItsPinOnly) {
  DutyMeter meter(Output::kEna);
  meter.restart(0, false);
  for (uint64_t period = 0; period < 10; ++period) {
    meter.on_edge(PinEdge{period * 400, Output::kEna, true});
    meter.on_edge(PinEdge{period * 400 + 100, Output::kEna, false});
    meter.on_edge(PinEdge{period * 400 + 50, Output::kEnb, true});  // another pin: ignored
  }
  EXPECT_DOUBLE_EQ(meter.duty(4000), 0.25);
  EXPECT_EQ(meter.edges(), 20u);
  meter.restart(4000, true);
  EXPECT_DOUBLE_EQ(meter.duty(5000), 1.0);
}

TEST(IntervalJitter, IsPeakToPeakOfStepIntervals) {
  std::vector<StepCounter::Step> steps;
  const uint64_t cycles[] = {0, 1000, 2003, 2998, 4000, 5010};
  for (uint64_t c : cycles) steps.push_back({c, 1});
  EXPECT_EQ(avrsim::interval_jitter(steps, 0, steps.size()), 1010u - 995u);
  EXPECT_EQ(avrsim::interval_jitter(steps, 0, 2), 0u);  // one interval: no spread
}

}  // namespace
