// Platter physics on its own, driven by coil patterns that the test generates (a trapezoidal
// step sequence written here, independent of the firmware's planner).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/platter_history.h"
#include "sim/platter_physics.h"

namespace {

// Half-step coil patterns IN1..IN4 as an L298N wiring sheet gives them: A+, A+B+, B+, A-B+, ...
const uint8_t kPattern[8] = {0x1, 0x5, 0x4, 0x6, 0x2, 0xA, 0x8, 0x9};

uint64_t cycles(double s) {
  return static_cast<uint64_t>(s * sim::kCpuHz);
}

// Times of the steps of a trapezoidal move of n steps from rest, starting at t0.
std::vector<double> step_times(int n, double max_speed, double accel, double t0) {
  std::vector<double> t;
  const double ramp_steps = std::min(n / 2.0, max_speed * max_speed / (2 * accel));
  const double ramp_time = std::sqrt(2 * ramp_steps / accel);
  const double cruise_time = (n - 2 * ramp_steps) / max_speed;
  for (int i = 1; i <= n; ++i) {
    double s;
    if (i <= ramp_steps) {
      s = std::sqrt(2 * i / accel);
    } else if (i <= n - ramp_steps) {
      s = ramp_time + (i - ramp_steps) / max_speed;
    } else {
      s = 2 * ramp_time + cruise_time - std::sqrt(2 * (n - i) / accel);
    }
    t.push_back(t0 + s);
  }
  return t;
}

class Drive {
 public:
  explicit Drive(sim::Platter& p) : p_(p) {
    p_.set_duty(0, 255, 255);
    p_.set_bridge(0, kPattern[0]);
  }
  // Moves n steps (signed) and holds for a quarter second; returns the end time.
  double move(int n, double max_speed, double accel) {
    for (double t : step_times(std::abs(n), max_speed, accel, t_)) {
      phase_ = (phase_ + (n > 0 ? 1 : 7)) % 8;
      p_.set_bridge(cycles(t), kPattern[phase_]);
      t_ = t;
    }
    t_ += 0.25;
    p_.advance_to(cycles(t_));
    return t_;
  }

 private:
  sim::Platter& p_;
  int phase_ = 0;
  double t_ = 0.01;
};

profile::MachineProfile stepper_profile() {
  return profile::MachineProfile{};
}  // 200 × 2, 6:1

double commanded_deg(const sim::Platter& p, const profile::MachineProfile& m) {
  return p.commanded_steps() * 360.0 / m.steps_per_platter_rev();
}

TEST(Platter, FollowsAMoveAtTheProfilesSpeedAndAcceleration) {
  const auto m = stepper_profile();
  sim::PlatterParams params;
  sim::Platter p(m, params);
  Drive drive(p);
  drive.move(1200, m.max_speed, m.acceleration);  // half a platter turn
  EXPECT_EQ(p.commanded_steps(), 1200);
  EXPECT_EQ(p.lost_steps(), 0);
  EXPECT_NEAR(commanded_deg(p, m), 180.0, 1e-9);
  EXPECT_NEAR(p.platter_deg(), 180.0, params.backlash_deg / 2 + 0.02);
  drive.move(-600, m.max_speed, m.acceleration);
  EXPECT_NEAR(p.platter_deg(), 90.0, params.backlash_deg / 2 + 0.02);
}

TEST(Platter, TooMuchAccelerationLosesSteps) {
  const auto m = stepper_profile();
  sim::Platter p(m, sim::PlatterParams{});
  Drive drive(p);
  drive.move(1200, 3000, 400000);
  EXPECT_EQ(p.commanded_steps(), 1200);
  EXPECT_NE(p.lost_steps(), 0);
  EXPECT_EQ(p.lost_steps() % 8, 0) << "a stepper loses whole electrical cycles (4 full steps)";
  EXPECT_GT(std::abs(p.platter_deg() - 180.0), 1.0)
      << "the true angle drifts from the believed one";
  EXPECT_NEAR(p.platter_deg(), 180.0 - p.lost_steps() * 360.0 / m.steps_per_platter_rev(), 0.2);
}

TEST(Platter, TooHighSpeedLosesSteps) {
  const auto m = stepper_profile();
  sim::Platter p(m, sim::PlatterParams{});
  Drive drive(p);
  drive.move(2400, 6000, m.acceleration * 4.0);
  EXPECT_GT(p.lost_steps(), 0) << "pull-out torque falls with speed";
}

TEST(Platter, BacklashShowsOnReversal) {
  const auto m = stepper_profile();
  sim::PlatterParams params;
  params.backlash_deg = 0.5;
  sim::Platter p(m, params);
  Drive drive(p);
  drive.move(200, m.max_speed, m.acceleration);
  const double forward = p.platter_deg() - commanded_deg(p, m);
  drive.move(-100, m.max_speed, m.acceleration);
  drive.move(100, m.max_speed, m.acceleration);
  drive.move(-100, m.max_speed, m.acceleration);
  const double backward = p.platter_deg() - commanded_deg(p, m);
  // The gap, less what the ringing of the last slow steps carries the platter across it.
  EXPECT_GT(backward - forward, 0.35);
  EXPECT_LT(backward - forward, 0.53);
  sim::PlatterParams tight;
  tight.backlash_deg = 0;
  sim::Platter q(m, tight);
  Drive(q).move(200, m.max_speed, m.acceleration);
  EXPECT_NEAR(q.platter_deg(), commanded_deg(q, m), 0.01) << "no gap, no offset";
}

TEST(Platter, LoseStepsFaultSlipsAtItsRate) {
  const auto m = stepper_profile();
  sim::MechanicalFaults faults;
  faults.lose_step_rate = 0.01;
  faults.seed = 7;
  sim::Platter p(m, sim::PlatterParams{}, faults);
  Drive drive(p);
  drive.move(4000, m.max_speed, m.acceleration);
  const double slips = p.injected_lost_steps() / 8.0;
  EXPECT_NEAR(slips, 40, 5 * std::sqrt(40.0));  // binomial(4000, 0.01), five sigma
  EXPECT_EQ(p.lost_steps(), p.injected_lost_steps());
}

TEST(Platter, StallsAtTheConfiguredAngle) {
  const auto m = stepper_profile();
  sim::MechanicalFaults faults;
  faults.stall_deg = 10.0;
  sim::Platter p(m, sim::PlatterParams{}, faults);
  Drive drive(p);
  drive.move(200, m.max_speed, m.acceleration);  // 30 degrees commanded
  EXPECT_TRUE(p.stalled());
  EXPECT_NEAR(p.platter_deg(), 10.0, 1e-6);
  EXPECT_GT(p.lost_steps(), 100);
}

TEST(Platter, StallEndsAfterItsDuration) {
  const auto m = stepper_profile();
  sim::MechanicalFaults faults;
  faults.stall_deg = 10.0;
  faults.stall_for_s = 0.1;
  sim::Platter p(m, sim::PlatterParams{}, faults);
  Drive drive(p);
  drive.move(200, m.max_speed, m.acceleration);
  EXPECT_FALSE(p.stalled());
  drive.move(200, m.max_speed, m.acceleration);
  EXPECT_GT(p.platter_deg(), 20.0) << "moves again once the jam is gone";
}

TEST(Platter, HomeSwitchClosesAtItsAngle) {
  const auto m = stepper_profile();
  sim::PlatterParams params;
  params.home_deg = 90.0;
  sim::Platter p(m, params);
  Drive drive(p);
  EXPECT_FALSE(p.home_active());
  drive.move(600, m.max_speed, m.acceleration);
  EXPECT_TRUE(p.home_active());
  drive.move(20, m.max_speed, m.acceleration);  // 3 degrees further
  EXPECT_FALSE(p.home_active());
}

profile::MachineProfile dc_profile() {
  profile::MachineProfile m;
  m.motor_type = profile::MotorType::kDc;
  m.encoder_cpr = 1000;
  return m;
}

TEST(PlatterDc, FirstOrderSpeedResponseAndEncoder) {
  const auto m = dc_profile();
  sim::PlatterParams params;
  sim::Platter p(m, params);
  p.set_bridge(0, 0x1);  // IN1 high, IN2 low: forward
  p.set_duty(0, 200, 0);
  const double friction = 0.9 * m.dc_pwm_min / 255.0;
  const double steady = params.dc_no_load_rpm * 2 * M_PI / 60 * (200 / 255.0 - friction);
  p.advance_to(cycles(params.dc_tau_s));
  EXPECT_NEAR(p.motor_speed_rad_s() / steady, 1 - std::exp(-1.0), 0.02);
  p.advance_to(cycles(2.0));
  EXPECT_NEAR(p.motor_speed_rad_s(), steady, steady * 0.01);
  // Output shaft angle from the encoder, platter from the gear ratio.
  const double shaft_turns = p.encoder_count() / 1000.0;
  EXPECT_GT(shaft_turns, 0.5);
  EXPECT_NEAR(p.platter_deg(), shaft_turns * 360.0 * 16 / 96, params.backlash_deg / 2 + 0.5);
}

TEST(PlatterDc, BelowTheStartingDutyNothingTurns) {
  const auto m = dc_profile();
  sim::Platter p(m, sim::PlatterParams{});
  p.set_bridge(0, 0x2);
  p.set_duty(0, m.dc_pwm_min / 2, 0);
  p.advance_to(cycles(1.0));
  EXPECT_EQ(p.motor_speed_rad_s(), 0.0);
  EXPECT_EQ(p.encoder_count(), 0);
}

TEST(PlatterDc, IndexPulseOncePerPlatterTurn) {
  const auto m = dc_profile();
  sim::PlatterParams params;
  params.index_deg = 5.0;
  sim::Platter p(m, params);
  p.set_bridge(0, 0x1);
  p.set_duty(0, 255, 0);
  int pulses = 0;
  bool was = p.index_active();
  const double start = p.platter_deg();
  for (double t = 0; t < 20; t += 0.0005) {
    p.advance_to(cycles(t));
    if (p.index_active() && !was) ++pulses;
    was = p.index_active();
  }
  const double turns = (p.platter_deg() - start) / 360.0;
  ASSERT_GT(turns, 1.5);
  EXPECT_NEAR(pulses, std::floor(turns + (5.0 - start) / 360.0), 1.0);
  EXPECT_GE(pulses, 1);
}

TEST(PlatterHistory, InterpolatesBetweenSamples) {
  sim::PlatterHistory h(4.0, 3);
  h.record(0.0, 0.0);
  h.record(1.0, 10.0);
  h.record(2.0, 30.0);
  EXPECT_DOUBLE_EQ(h.true_angle_deg(0.5), 5.0);
  EXPECT_DOUBLE_EQ(h.true_angle_deg(1.5), 20.0);
  h.record(3.0, 30.0);  // the oldest sample falls out
  EXPECT_DOUBLE_EQ(h.true_angle_deg(0.2), 10.0);
  EXPECT_DOUBLE_EQ(h.now_s(), 3.0);
  EXPECT_DOUBLE_EQ(h.speedup(), 4.0);
}

}  // namespace
