// DC gear motor mode on a simulated motor: closed-loop speed and position on the encoder,
// stall alarm, and the index-pulse angle estimate with its uncertainty.
#include <gtest/gtest.h>

#include <cstdlib>

#include "fake_hal.h"
#include "test_board.h"

namespace {

using test::Board;
using test::Msg;

// DC motor with a 600-count encoder per output turn and a 1:1 platter: 600 counts per turn.
void dc_with_encoder(Board& b) {
  fake_hal::set_dc_model(true, 2000);
  ASSERT_EQ(b.command("SET motor=1 encoder_cpr=600 gear_motor=1 gear_platter=1").word, "ok");
  ASSERT_EQ(b.command("SET max_speed=1500 accel=3000 settle_ms=50").word, "ok");
}

TEST(DcMotor, SpinHoldsTheSpeedOnTheEncoder) {
  Board b;
  dc_with_encoder(b);
  ASSERT_EQ(b.command("SPIN speed=600").word, "ok");
  b.run_ms(1500);
  EXPECT_NEAR(fake_hal::dc_speed(), 600, 40);
  EXPECT_NEAR(b.status().num("speed"), 600, 120);
  EXPECT_EQ(fake_hal::bridge_inputs() & 0x3, 0x1);  // IN1 high, IN2 low: forward
  ASSERT_EQ(b.command("STOP").word, "ok");
  b.wait_event("@done", 3000);
  EXPECT_EQ(fake_hal::bridge_inputs() & 0x3, 0x3);  // braked
}

TEST(DcMotor, MoveReachesTheTargetCount) {
  Board b;
  dc_with_encoder(b);
  ASSERT_EQ(b.command("N4 MOVE deg=90").word, "ok");  // 150 counts
  const Msg done = b.wait_event("@done", 5000);
  EXPECT_EQ(done.seq, 4);
  EXPECT_NEAR(done.num("pos"), 150, 3);
  ASSERT_EQ(b.command("MOVE deg=-90").word, "ok");
  EXPECT_NEAR(b.wait_event("@done", 5000).num("pos"), -150, 3);
}

TEST(DcMotor, BlockedShaftRaisesTheStallAlarm) {
  Board b;
  dc_with_encoder(b);
  fake_hal::set_dc_stalled(true);
  ASSERT_EQ(b.command("SPIN speed=600").word, "ok");
  const Msg alarm = b.wait_event("@alarm", 2000);
  EXPECT_EQ(alarm.num("code"), 2);
  EXPECT_EQ(alarm.get("msg"), "stall");
  EXPECT_EQ(fake_hal::ena(), 0);
  EXPECT_EQ(fake_hal::bridge_inputs(), 0);
  fake_hal::outputs_driven_since_last_check();
  b.run_ms(50);
  EXPECT_FALSE(fake_hal::outputs_driven_since_last_check());
}

TEST(DcMotor, WithoutEncoderTheAngleIsEstimatedFromTheIndexWithItsUncertainty) {
  Board b;
  // No encoder: positions are milli-degrees; max_speed is the platter's speed at pwm_max.
  fake_hal::set_dc_model(true, 2000, 1000);  // the model's own counts: 1000 per platter turn
  ASSERT_EQ(b.command("SET motor=1 encoder_cpr=0 max_speed=720000 pwm_min=0").word, "ok");
  ASSERT_EQ(b.command("SET accel=1000000").word, "ok");  // milli-degrees/s^2
  EXPECT_EQ(b.command("MOVE deg=90").num("code"), 14);   // no closed-loop positioning
  ASSERT_EQ(b.command("SPIN rpm=60").word, "ok");  // 360 deg/s: half of max, about 1000 counts/s
  b.run_ms(200);
  EXPECT_EQ(b.status().milli("unc"), 180000);  // before two index pulses: unknown
  b.run_ms(4000);
  const Msg st = b.status();
  ASSERT_TRUE(st.has("unc"));
  EXPECT_LT(st.milli("unc"), 20000);
  EXPECT_GT(st.milli("unc"), 0);
  EXPECT_GT(st.num("speed"), 300000);  // measured from the index period, milli-degrees/s
  EXPECT_LT(st.num("speed"), 420000);
}

TEST(DcMotor, HomeOnTheIndexPulseMakesItsEdgeZero) {
  Board b;
  dc_with_encoder(b);
  fake_hal::set_dc_model(true, 2000, 600);  // the index closes once per 600 counts
  ASSERT_EQ(b.command("SET home_speed=300").word, "ok");
  fake_hal::set_encoder(100);
  ASSERT_EQ(b.command("N5 HOME").word, "ok");
  const Msg done = b.wait_event("@done", 5000);
  EXPECT_EQ(done.seq, 5);
  EXPECT_EQ(b.status().num("homed"), 1);
  // Stopped a little past the edge at 600 counts, which is now 0.
  EXPECT_GE(done.num("pos"), 0);
  EXPECT_LT(done.num("pos"), 60);
  EXPECT_NEAR(fake_hal::dc_speed(), 0, 1);
}

TEST(DcMotor, ManualModeWithoutEncoderDrivesThePotDuty) {
  Board b;
  fake_hal::set_dc_model(true);
  ASSERT_EQ(b.command("SET motor=1 encoder_cpr=0").word, "ok");
  fake_hal::set_pot(800);
  ASSERT_EQ(b.command("MANUAL on").word, "ok");
  b.run_ms(100);
  EXPECT_EQ(fake_hal::ena(), 800 >> 2);
  EXPECT_EQ(fake_hal::bridge_inputs() & 0x3, 0x1);
}

}  // namespace
