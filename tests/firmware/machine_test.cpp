// The machine state machine: `ok` then `@done` after the settle time, degree moves without
// accumulated rounding, feed hold and resume, STOP, spin reports, homing and manual mode.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fake_hal.h"
#include "test_board.h"

namespace {

using test::Board;
using test::Msg;

TEST(Machine, DoneComesAfterTheMotionAndTheSettleTime) {
  Board b;
  const Msg ok = b.command("N7 MOVE deg=90");
  EXPECT_EQ(ok.num("target"), 600);
  EXPECT_EQ(ok.milli("deg"), 90000);
  EXPECT_EQ(b.status().get("state"), "moving");
  // 600 steps at 800 steps/s with 0.5 s ramps: about 1.25 s of motion.
  uint32_t ms = 0;
  while (b.status().get("state") == "moving" && ms < 3000) {
    b.run_ms(10);
    ms += 10;
  }
  EXPECT_EQ(b.status().get("state"), "settling");
  EXPECT_TRUE(b.take("@done").empty());
  b.run_ms(240);
  EXPECT_TRUE(b.take("@done").empty());  // settle_ms = 250
  const Msg done = b.wait_event("@done", 20);
  EXPECT_EQ(done.seq, 7);
  EXPECT_EQ(done.num("pos"), 600);
  EXPECT_EQ(done.milli("deg"), 90000);
  EXPECT_TRUE(done.bare.empty());
  EXPECT_EQ(b.status().get("state"), "idle");
}

// "4.5" with three decimals, as a host writes angles.
std::string degrees(int milli) {
  char text[24];
  std::snprintf(text, sizeof text, "%s%d.%03d", milli < 0 ? "-" : "", std::abs(milli) / 1000,
                std::abs(milli) % 1000);
  return text;
}

TEST(Machine, EightyMovesOf4Point5DegreesCloseTheCircleExactly) {
  // 200 full steps per platter turn: 4.5 degrees is 2.5 steps, so each move is 2 or 3 steps.
  Board b;
  ASSERT_EQ(b.command("SET step_mode=1 gear_motor=1 gear_platter=1 settle_ms=0").word, "ok");
  long previous = 0;
  for (int i = 0; i < 80; ++i) {
    ASSERT_EQ(b.command("MOVR deg=4.5").word, "ok");
    const long pos = b.wait_event("@done").num("pos");
    EXPECT_TRUE(pos - previous == 2 || pos - previous == 3) << "move " << i;
    previous = pos;
  }
  Msg st = b.status();
  EXPECT_EQ(st.num("pos"), 200);
  EXPECT_EQ(st.milli("deg"), 360000);
  for (int i = 0; i < 80; ++i) {
    ASSERT_EQ(b.command("MOVR deg=-4.5").word, "ok");
    b.wait_event("@done");
  }
  EXPECT_EQ(b.status().num("pos"), 0);
}

TEST(Machine, AbsoluteDegreeTargetsAreRoundedIndependently) {
  // 200 full steps x 97/16 = 1212.5 steps per turn: no angle step is a whole number of steps.
  Board b;
  ASSERT_EQ(b.command("SET step_mode=1 gear_platter=97 settle_ms=0").word, "ok");
  for (int i = 1; i <= 80; ++i) {
    ASSERT_EQ(b.command("MOVE deg=" + degrees(i * 4500)).word, "ok");
    const long pos = b.wait_event("@done").num("pos");
    EXPECT_EQ(pos, std::lround(i * 4.5 * 1212.5 / 360)) << "target " << i * 4.5;
  }
  EXPECT_EQ(b.status().num("pos"), 1213);  // 1212.5 rounds away from zero
  ASSERT_EQ(b.command("MOVE deg=0").word, "ok");
  EXPECT_EQ(b.wait_event("@done").num("pos"), 0);
}

TEST(Machine, RelativeStepsAndAbsoluteSteps) {
  Board b;
  ASSERT_EQ(b.command("SET settle_ms=0").word, "ok");
  ASSERT_EQ(b.command("MOVE steps=-120").word, "ok");
  EXPECT_EQ(b.wait_event("@done").num("pos"), -120);
  ASSERT_EQ(b.command("MOVR steps=20").word, "ok");
  const Msg done = b.wait_event("@done");
  EXPECT_EQ(done.num("pos"), -100);
  EXPECT_EQ(done.milli("deg"), -15000);
}

TEST(Machine, SecondMotionWhileMovingIsBusyAndSpinIsWrongState) {
  Board b;
  ASSERT_EQ(b.command("MOVE deg=90").word, "ok");
  Msg m = b.command("MOVE deg=10");
  EXPECT_EQ(m.num("code"), 10);
  EXPECT_EQ(b.command("HOME").num("code"), 10);
  b.wait_event("@done");
  ASSERT_EQ(b.command("SPIN rpm=2").word, "ok");
  EXPECT_EQ(b.command("MOVE deg=10").num("code"), 12);
  EXPECT_EQ(b.command("MANUAL on").num("code"), 12);
}

TEST(Machine, StopCancelsAMoveAndItsDoneSaysStopped) {
  Board b;
  ASSERT_EQ(b.command("N3 MOVE deg=360").word, "ok");
  b.run_ms(800);
  ASSERT_EQ(b.command("N4 STOP").word, "ok");
  const Msg done = b.wait_event("@done");
  EXPECT_EQ(done.seq, 3);
  ASSERT_EQ(done.bare.size(), 1u);
  EXPECT_EQ(done.bare[0], "stopped");
  EXPECT_LT(done.num("pos"), 2400);
  // The next relative move counts from where it stopped.
  ASSERT_EQ(b.command("MOVR steps=10").word, "ok");
  EXPECT_EQ(b.wait_event("@done").num("pos"), done.num("pos") + 10);
}

TEST(Machine, FeedHoldPausesAndResumeFinishesTheSameTarget) {
  Board b;
  ASSERT_EQ(b.command("N8 MOVE deg=180").word, "ok");
  b.run_ms(700);
  b.bytes("!");
  b.run_ms(1000);
  Msg st = b.status();
  EXPECT_EQ(st.get("state"), "hold");
  const long held = st.num("pos");
  b.run_ms(500);
  EXPECT_EQ(b.status().num("pos"), held);
  EXPECT_TRUE(b.take("@done").empty());
  b.bytes("~");
  const Msg done = b.wait_event("@done");
  EXPECT_EQ(done.seq, 8);
  EXPECT_EQ(done.num("pos"), 1200);
  EXPECT_TRUE(done.bare.empty());
}

TEST(Machine, SpinSendsPositionReportsAndEndsWithDoneAfterStop) {
  Board b;
  ASSERT_EQ(b.command("N2 SPIN rpm=5").word, "ok");  // 200 steps/s
  b.run_ms(1000);
  const auto pos = b.take("@pos");
  EXPECT_GE(pos.size(), 9u);  // every 100 ms
  EXPECT_LT(pos.front().num("pos"), pos.back().num("pos"));
  EXPECT_GT(pos.back().num("t"), pos.front().num("t"));
  EXPECT_EQ(b.status().num("speed"), 200);
  ASSERT_EQ(b.command("SPIN rpm=-5").word, "ok");  // a new speed while spinning is fine
  b.run_ms(1000);
  EXPECT_EQ(b.status().num("speed"), -200);
  ASSERT_EQ(b.command("STOP").word, "ok");
  const Msg done = b.wait_event("@done");
  EXPECT_FALSE(done.has_seq);  // the last SPIN had no sequence number
  EXPECT_TRUE(done.bare.empty());
  EXPECT_EQ(b.status().get("state"), "idle");
}

TEST(Machine, HomeFindsTheSwitchEdgeAndMakesItZero) {
  Board b;
  ASSERT_EQ(b.command("MOVR steps=100").word, "ok");
  b.wait_event("@done");
  ASSERT_EQ(b.command("N9 HOME").word, "ok");
  EXPECT_EQ(b.status().get("state"), "homing");
  b.run_ms(1000);  // 200 steps/s: 200 more steps
  fake_hal::set_home(true);
  const Msg done = b.wait_event("@done");
  EXPECT_EQ(done.seq, 9);
  const Msg st = b.status();
  EXPECT_EQ(st.num("homed"), 1);
  EXPECT_EQ(st.num("pos"), done.num("pos"));
  EXPECT_GT(st.num("pos"), 0);  // it stopped with deceleration after the edge
  // 200 steps/s at 1600 steps/s^2 stops in 12.5 steps, starting within 2 ms of steps
  // (plus the main loop's reaction time to the edge).
  EXPECT_LE(st.num("pos"), 15);
}

TEST(Machine, HomeWithoutSwitchEdgeRaisesTheHomingAlarm) {
  Board b;
  ASSERT_EQ(b.command("SET home_speed=800").word, "ok");
  ASSERT_EQ(b.command("HOME").word, "ok");
  const Msg alarm = b.wait_event("@alarm", 6000);  // 1.25 turns = 3000 steps
  EXPECT_EQ(alarm.num("code"), 3);
  EXPECT_EQ(alarm.get("msg"), "homing_failed");
  EXPECT_GE(b.status().num("pos"), 3000);
}

TEST(Machine, HomeWithoutSwitchFittedIsNotSupported) {
  Board b;
  ASSERT_EQ(b.command("SET home_switch=0").word, "ok");
  EXPECT_EQ(b.command("HOME").num("code"), 14);
}

TEST(Machine, ManualModeFollowsThePotentiometer) {
  Board b;
  fake_hal::set_pot(512);  // half of 800 steps/s
  ASSERT_EQ(b.command("MANUAL on").word, "ok");
  b.run_ms(1500);
  Msg st = b.status();
  EXPECT_EQ(st.get("state"), "manual");
  EXPECT_NEAR(st.num("speed"), 400, 2);
  fake_hal::set_pot(0);
  b.run_ms(1000);
  EXPECT_EQ(b.status().num("speed"), 0);
  ASSERT_EQ(b.command("MANUAL off").word, "ok");
  b.wait_event("@done");
  EXPECT_EQ(b.status().get("state"), "idle");
}

TEST(Machine, ManualOffEndsAHeldManualMode) {
  Board b;
  fake_hal::set_pot(512);
  ASSERT_EQ(b.command("MANUAL on").word, "ok");
  b.run_ms(500);
  b.bytes("!");
  b.run_ms(1000);
  EXPECT_EQ(b.status().get("state"), "hold");
  ASSERT_EQ(b.command("MANUAL off").word, "ok");
  b.wait_event("@done");
  EXPECT_EQ(b.status().get("state"), "idle");
  b.bytes("~");  // nothing left to resume
  b.run_ms(200);
  EXPECT_EQ(b.status().get("state"), "idle");
}

TEST(Machine, ZeroRedefinesThePosition) {
  Board b;
  ASSERT_EQ(b.command("MOVR steps=42").word, "ok");
  b.wait_event("@done");
  ASSERT_EQ(b.command("ZERO").word, "ok");
  const Msg st = b.status();
  EXPECT_EQ(st.num("pos"), 0);
  ASSERT_EQ(b.command("MOVR deg=4.5").word, "ok");
  EXPECT_EQ(b.wait_event("@done").num("pos"), 30);
}

}  // namespace
