// The alarm latch: e-stop (input and command), watchdog reset; alarms stop the motor at once,
// switch the outputs off, refuse motion with code 11 and clear only when the cause is gone.
#include <gtest/gtest.h>

#include "fake_hal.h"
#include "test_board.h"

namespace {

using test::Board;
using test::Msg;

TEST(Safety, EstopInputStopsAtOnceAndLatches) {
  Board b;
  ASSERT_EQ(b.command("N1 SPIN rpm=10").word, "ok");
  b.run_ms(500);
  fake_hal::set_estop(true);
  b.run_ms(1);
  const Msg alarm = b.wait_event("@alarm", 5);
  EXPECT_EQ(alarm.num("code"), 1);
  EXPECT_EQ(alarm.get("msg"), "estop");
  EXPECT_FALSE(fake_hal::step_timer_armed());
  EXPECT_EQ(fake_hal::ena(), 0);
  EXPECT_EQ(fake_hal::bridge_inputs(), 0);
  EXPECT_TRUE(fake_hal::led());
  fake_hal::take_steps();
  fake_hal::outputs_driven_since_last_check();
  b.run_ms(100);
  EXPECT_TRUE(fake_hal::take_steps().empty());
  EXPECT_FALSE(fake_hal::outputs_driven_since_last_check()) << "no glitch while the alarm holds";
  Msg st = b.status();
  EXPECT_EQ(st.get("state"), "alarm");
  EXPECT_EQ(st.get("alarm"), "estop");
  EXPECT_EQ(st.num("homed"), 0);
  EXPECT_TRUE(b.take("@done").empty());  // the alarm replaces the motion's @done
}

TEST(Safety, MotionIsRefusedWhileAlarmedAndClearNeedsTheCauseGone) {
  Board b;
  fake_hal::set_estop(true);
  b.run_ms(2);
  for (const char* cmd :
       {"MOVE deg=10", "MOVR steps=1", "SPIN rpm=1", "HOME", "MANUAL on", "OUT on", "ZERO"}) {
    EXPECT_EQ(b.command(cmd).num("code"), 11) << cmd;
  }
  EXPECT_EQ(b.command("STATUS").word, "ok");  // reading is always allowed
  EXPECT_EQ(b.command("CLEAR").num("code"), 11);
  fake_hal::set_estop(false);
  EXPECT_EQ(b.command("CLEAR").word, "ok");
  EXPECT_FALSE(fake_hal::led());
  EXPECT_EQ(b.status().get("state"), "idle");
  ASSERT_EQ(b.command("MOVR steps=5").word, "ok");
  EXPECT_EQ(b.wait_event("@done").num("pos"), 5);
}

TEST(Safety, EstopCommandLatchesTheSameAlarm) {
  Board b;
  ASSERT_EQ(b.command("MOVE deg=180").word, "ok");
  b.run_ms(300);
  ASSERT_EQ(b.command("ESTOP").word, "ok");
  EXPECT_EQ(b.wait_event("@alarm", 5).num("code"), 1);
  EXPECT_FALSE(fake_hal::step_timer_armed());
  const long pos = b.status().num("pos");
  b.run_ms(100);
  EXPECT_EQ(b.status().num("pos"), pos);
  EXPECT_EQ(b.command("CLEAR").word, "ok");
  // After the alarm the angle follows the steps where it stopped.
  ASSERT_EQ(b.command("MOVR steps=10").word, "ok");
  EXPECT_EQ(b.wait_event("@done").num("pos"), pos + 10);
}

TEST(Safety, WatchdogResetRaisesTheWatchdogAlarmAfterTheBanner) {
  Board b(false, /*watchdog_reset=*/true);
  ASSERT_GE(b.lines().size(), 2u);
  EXPECT_EQ(b.lines()[0].word, "@boot");
  const Msg alarm = b.wait_event("@alarm", 1);
  EXPECT_EQ(alarm.num("code"), 4);
  EXPECT_EQ(alarm.get("msg"), "watchdog");
  EXPECT_EQ(b.command("CLEAR").word, "ok");
}

TEST(Safety, MainLoopKicksTheWatchdog) {
  Board b;
  const uint32_t before = fake_hal::watchdog_kicks();
  b.run_ms(10);
  EXPECT_GE(fake_hal::watchdog_kicks() - before, 10u);
}

TEST(Safety, SecondAlarmKeepsTheFirstCause) {
  Board b;
  ASSERT_EQ(b.command("ESTOP").word, "ok");
  b.run_ms(1);
  ASSERT_EQ(b.command("SET home_speed=800").word, "ok");  // configuration stays possible
  EXPECT_EQ(b.status().get("alarm"), "estop");
}

}  // namespace
