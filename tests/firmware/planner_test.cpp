// The trapezoid planner: step times from the segments (adds only, as in the ISR) against the
// exact continuous profile, exact end positions, shapes, spin speed changes and stops.
#include "planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fake_hal.h"
#include "firmware.h"
#include "settings.h"
#include "stepper.h"

namespace {

constexpr double kHz = 16e6;

// Runs a planned motion to its end; returns the step times in seconds from `t0`.
std::vector<double> run_steps(uint64_t t0, uint32_t max_ms = 20000) {
  std::vector<double> times;
  for (uint32_t ms = 0; ms < max_ms && (planner::active() || stepper::running()); ms += 10) {
    fake_hal::advance_ms(10);
  }
  for (const fake_hal::StepEvent& e : fake_hal::take_steps()) {
    times.push_back(static_cast<double>(e.cycle - t0) / kHz);
  }
  return times;
}

// Position of the exact continuous trapezoid (rest to rest over n steps) at time t.
double exact_position(double t, double n, double a, double v) {
  double ta = v / a;
  double da = v * v / (2 * a);
  if (2 * da > n) {  // triangle: never reaches v
    ta = std::sqrt(n / a);
    da = n / 2;
    v = a * ta;
  }
  const double tc = (n - 2 * da) / v;
  if (t <= ta) return 0.5 * a * t * t;
  if (t <= ta + tc) return da + v * (t - ta);
  const double td = t - ta - tc;
  if (td >= ta) return n;
  return da + v * tc + v * td - 0.5 * a * td * td;
}

class Planner : public ::testing::Test {
 protected:
  void SetUp() override {
    fake_hal::reset();
    firmware::setup();
    fake_hal::take_output();
  }
  void configure(int32_t accel, int32_t max_speed) {
    settings::config.accel = accel;
    settings::config.max_speed = max_speed;
  }
  // Plans a move and checks every step against the exact profile: within one step.
  void check_move(int32_t steps, int32_t accel, int32_t max_speed) {
    configure(accel, max_speed);
    const int32_t start = stepper::position();
    const uint64_t t0 = fake_hal::cycle();
    planner::move(steps);
    const std::vector<double> t = run_steps(t0);
    const int32_t n = steps >= 0 ? steps : -steps;
    ASSERT_EQ(static_cast<int32_t>(t.size()), n);
    EXPECT_EQ(stepper::position(), start + steps);
    double worst = 0;
    for (int32_t k = 0; k < n; ++k) {
      const double err = std::fabs(exact_position(t[k], n, accel, max_speed) - (k + 1));
      worst = std::max(worst, err);
    }
    EXPECT_LE(worst, 1.0) << steps << " steps at " << accel << " steps/s^2, " << max_speed;
  }
};

TEST_F(Planner, TrapezoidMovesFollowTheExactProfileWithinAStep) {
  check_move(2400, 1600, 800);   // long cruise
  check_move(-2400, 1600, 800);  // and backwards
  check_move(300, 1600, 800);    // just reaches cruise
  check_move(100, 1600, 800);    // triangle
  check_move(7, 1600, 800);      // tiny
  check_move(1, 1600, 800);
  check_move(20000, 200000, 30000);  // the fastest the ISR is asked to do
  check_move(500, 10, 30000);        // slowest acceleration: intervals far beyond 16 bits
}

TEST_F(Planner, SegmentTotalsMatchTheExactRampTimes) {
  configure(1600, 800);
  const uint64_t t0 = fake_hal::cycle();
  planner::move(2400);
  const std::vector<double> t = run_steps(t0);
  ASSERT_EQ(t.size(), 2400u);
  // Ramp step k (1-based) of a rest start is at sqrt(2k/a) exactly; the planner's times from
  // segments of added intervals must agree to a small part of the step's own interval.
  const int32_t n_cruise = 800 * 800 / (2 * 1600);
  const auto ramp = [](int32_t k) { return std::sqrt(2.0 * k / 1600); };
  for (int32_t k = 1; k <= n_cruise; ++k) {
    EXPECT_NEAR(t[k - 1], ramp(k), 0.01 * (ramp(k) - ramp(k - 1))) << "step " << k;
  }
  // Cruise at exactly 800 steps/s: 20,000 cycles apart.
  for (int32_t k = n_cruise + 1; k < 2400 - n_cruise - 1; ++k) {
    EXPECT_NEAR(t[k] - t[k - 1], 1.0 / 800, 2 / kHz) << "step " << k;
  }
  // Symmetric: the deceleration mirrors the acceleration.
  const double total = t.back();
  for (int32_t k = 1; k < n_cruise; ++k) {
    EXPECT_NEAR(total - t[2400 - 1 - k], ramp(k), 0.01 * (ramp(k + 1) - ramp(k))) << "step " << k;
  }
}

TEST_F(Planner, SpinReachesItsSpeedReversesThroughRestAndStops) {
  configure(1600, 800);
  const uint64_t t0 = fake_hal::cycle();
  planner::spin(400);
  fake_hal::advance_ms(1000);
  std::vector<fake_hal::StepEvent> s = fake_hal::take_steps();
  ASSERT_GT(s.size(), 10u);
  EXPECT_NEAR(static_cast<double>(s.back().cycle - s[s.size() - 2].cycle), kHz / 400, 2);
  EXPECT_EQ(planner::speed(), 400);
  planner::spin(-400);
  const int32_t before = stepper::position();
  fake_hal::advance_ms(2000);
  EXPECT_EQ(planner::speed(), -400);
  EXPECT_LT(stepper::position(), before);  // went on forwards, stopped, came back
  planner::stop();
  const int32_t at_stop = stepper::position();
  fake_hal::advance_ms(1000);
  EXPECT_FALSE(planner::active());
  EXPECT_FALSE(stepper::running());
  // Stopping from 400 steps/s at 1600 steps/s^2 takes v^2 / 2a = 50 steps; the queued
  // segments are dropped and the running one keeps at most 2 ms of steps (here one).
  EXPECT_LE(at_stop - stepper::position(), 50 + 1);
  EXPECT_GE(at_stop - stepper::position(), 50);
  (void)t0;
}

TEST_F(Planner, StopDuringAMoveDeceleratesAndDropsTheRest) {
  configure(1600, 800);
  planner::move(2400);
  fake_hal::advance_ms(1000);  // cruising
  planner::stop();
  fake_hal::advance_ms(2000);
  EXPECT_FALSE(stepper::running());
  EXPECT_LT(stepper::position(), 2400);
  EXPECT_GT(stepper::position(), 200);
  EXPECT_EQ(planner::remaining(), 0);
}

}  // namespace
