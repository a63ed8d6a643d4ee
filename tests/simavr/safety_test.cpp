// Alarms of the real turntable.elf: the e-stop input and command turn the bridge off and latch
// until CLEAR; a hung firmware is reset by the watchdog and says so; RESET is not an alarm.
#include "board_fixture.h"
#include "protocol/codes.h"

namespace simavr_test {
namespace {

class Safety : public FirmwareTest {
 protected:
  // After an alarm: nothing moves and ENA/ENB stay at duty 0 for 100 ms.
  void expect_outputs_off() {
    const uint64_t from = board->cycle();
    const size_t steps_before = steps.steps().size();
    ena->restart(from, board->level(avrsim::Output::kEna));
    enb->restart(from, board->level(avrsim::Output::kEnb));
    board->run_for(avrsim::SimulatedBoard::cycles_of(0.1));
    EXPECT_EQ(ena->duty(board->cycle()), 0.0) << "ENA still driven";
    EXPECT_EQ(enb->duty(board->cycle()), 0.0) << "ENB still driven";
    EXPECT_EQ(steps.steps().size(), steps_before) << "still stepping after the alarm";
  }

  static constexpr int kEstop = static_cast<int>(proto::Alarm::kEstop);
  static constexpr int kLocked = static_cast<int>(proto::Error::kAlarmLocked);
};

TEST_F(Safety, EstopInputStopsAtOnceAndLatchesUntilClear) {
  configure_stepper(2000, 20000);
  expect_ok("MOVR steps=5000");
  board->run_for(avrsim::SimulatedBoard::cycles_of(0.3));
  ASSERT_GT(steps.steps().size(), 50u) << "not moving:\n" << transcript();
  EXPECT_GT(ena->edges() + enb->edges() + board->level(avrsim::Output::kEna), 0u)
      << "ENA/ENB never driven while moving";

  const uint64_t pressed = board->cycle();
  board->set_input(avrsim::Input::kEstop, false);  // active low: the button is pressed
  const avrsim::ReceivedLine alarm = expect_event("@alarm", 0.05);
  EXPECT_EQ(alarm_code(alarm), kEstop) << alarm.raw;
  EXPECT_LT(alarm.cycle - pressed, avrsim::SimulatedBoard::cycles_of(0.02)) << "alarm too late";
  // The bridge is off within 1 ms of the press, then stays off.
  board->run_for(avrsim::SimulatedBoard::cycles_of(0.001));
  EXPECT_FALSE(board->level(avrsim::Output::kEna));
  EXPECT_FALSE(board->level(avrsim::Output::kEnb));
  expect_outputs_off();
  EXPECT_EQ(board->coils(), 0) << "IN1..IN4 should be low";

  EXPECT_EQ(expect_err("MOVR steps=10"), kLocked);
  board->set_input(avrsim::Input::kEstop, true);  // released: still latched
  board->run_for(avrsim::SimulatedBoard::cycles_of(0.05));
  EXPECT_EQ(expect_err("MOVE steps=0"), kLocked);
  expect_outputs_off();
  expect_ok("CLEAR");
  expect_ok("MOVR steps=10");
  expect_event("@done", 1.0);
}

TEST_F(Safety, ClearIsRefusedWhileTheEstopIsStillPressed) {
  board->set_input(avrsim::Input::kEstop, false);
  expect_event("@alarm", 0.05);
  expect_err("CLEAR");  // the cause is still there
  EXPECT_EQ(expect_err("MOVR steps=10"), kLocked);
}

TEST_F(Safety, EstopCommandLatchesTheSameAlarm) {
  expect_ok("ESTOP");
  const avrsim::ReceivedLine alarm = expect_event("@alarm", 0.05);
  EXPECT_EQ(alarm_code(alarm), kEstop) << alarm.raw;
  expect_outputs_off();
  EXPECT_EQ(expect_err("MOVR steps=10"), kLocked);
  expect_ok("CLEAR");
  expect_ok("MOVR steps=10");
  expect_event("@done", 1.0);
}

TEST_F(Safety, HungFirmwareIsResetByTheWatchdogAndRaisesItsAlarm) {
  configure_stepper(2000, 20000);
  expect_ok("MOVR steps=5000");
  board->run_for(avrsim::SimulatedBoard::cycles_of(0.1));
  const uint64_t hung = board->cycle();
  board->hang();
  const auto reboot = console->wait_event("@boot", 1.0);
  ASSERT_TRUE(reboot) << "no reset within 1 s of a hang: is the watchdog on?\n" << transcript();
  EXPECT_EQ(board->reset_count(), 1u);
  EXPECT_EQ(board->last_reset_cause(), avrsim::ResetCause::kWatchdog);
  EXPECT_LT(reboot->cycle - hung, avrsim::SimulatedBoard::cycles_of(0.5)) << "watchdog too slow";
  const avrsim::ReceivedLine alarm = expect_event("@alarm", 0.1);
  EXPECT_EQ(alarm_code(alarm), static_cast<int>(proto::Alarm::kWatchdog)) << alarm.raw;
  expect_outputs_off();
  EXPECT_EQ(expect_err("MOVR steps=10"), kLocked);
  expect_ok("CLEAR");
  expect_ok("MOVR steps=10");
  expect_event("@done", 1.0);
}

TEST_F(Safety, ExternalResetRebootsWithoutAnAlarm) {
  expect_ok("INFO");
  board->reset();
  const auto reboot = console->wait_event("@boot", 0.5);
  ASSERT_TRUE(reboot) << transcript();
  EXPECT_EQ(reboot->field("proto"), boot->field("proto"));
  EXPECT_EQ(board->reset_count(), 1u);
  EXPECT_EQ(board->last_reset_cause(), avrsim::ResetCause::kExternal);
  EXPECT_FALSE(console->wait_event("@alarm", 0.3)) << transcript();
  expect_ok("INFO");
}

}  // namespace
}  // namespace simavr_test
