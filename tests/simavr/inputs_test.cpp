// The real turntable.elf reading its inputs: the home switch (HOME finds it, or fails after
// 1.25 platter turns with an alarm) and the potentiometer on A0 in MANUAL mode.
#include <cstdlib>

#include "board_fixture.h"
#include "protocol/codes.h"

namespace simavr_test {
namespace {

class Inputs : public FirmwareTest {
 protected:
  // Runs `seconds` with the home switch closed (active low) while the coils are within
  // [from, to) half-steps of the start, as a cam on the platter would close it.
  void run_with_home_switch(double seconds, int64_t from, int64_t to) {
    const uint64_t end = board->cycle() + avrsim::SimulatedBoard::cycles_of(seconds);
    while (board->cycle() < end) {
      const int64_t at = std::abs(steps.position_half_steps());
      const bool released = !(at >= from && at < to);
      if (board->input(avrsim::Input::kHome) != released)
        board->set_input(avrsim::Input::kHome, released);
      board->run_for(avrsim::kCpuHz / 4000);  // 0.25 ms: a tenth of a step at 400 steps/s
    }
  }
  // Mean step rate over the next second.
  double step_rate() {
    const size_t from = steps.steps().size();
    board->run_for(avrsim::kCpuHz);
    return static_cast<double>(steps.steps().size() - from);
  }
};

TEST_F(Inputs, HomeStopsAtTheSwitchAndCountsFromItsEdge) {
  configure_stepper(2000, 8000);
  expect_ok("SET home_switch=1");
  expect_ok("SET home_speed=400");
  const uint16_t seq = console->send("HOME");
  ASSERT_TRUE(console->wait_reply(seq, 0.05)) << transcript();
  run_with_home_switch(2.5, 300, 340);
  const auto done = console->wait_event("@done", 0.5);
  ASSERT_TRUE(done) << "homing did not finish:\n" << transcript();
  EXPECT_EQ(done->line.seq, seq);
  // The switch closed at 300 half-steps; the platter is now that far past 0.
  const int64_t past_edge = std::abs(steps.position_half_steps()) - 300;
  ASSERT_TRUE(done->field("pos")) << done->raw;
  EXPECT_NEAR(std::stol(*done->field("pos")), static_cast<double>(past_edge), 1.0) << done->raw;
  console->send_raw(std::string(1, proto::kRealtimeStatus));
  const auto status = console->wait_event("@status", 0.05);
  ASSERT_TRUE(status) << transcript();
  EXPECT_EQ(status->field("homed"), "1") << status->raw;
}

TEST_F(Inputs, HomeWithoutASwitchEdgeFailsWithAnAlarm) {
  configure_stepper(4000, 20000);
  expect_ok("SET home_switch=1");
  expect_ok("SET home_speed=4000");
  const auto info = expect_ok("INFO");
  const double per_turn = std::stod(info.field("rev_num").value_or("0")) /
                          std::stod(info.field("rev_den").value_or("1"));
  expect_ok("HOME");
  const avrsim::ReceivedLine alarm = expect_event("@alarm", 3.0);
  EXPECT_EQ(alarm_code(alarm), static_cast<int>(proto::Alarm::kHomingFailed)) << alarm.raw;
  run_until_still(0.2, 1.0);
  const double turns = std::abs(steps.position_half_steps()) / per_turn;
  EXPECT_GT(turns, 1.2) << "gave up early";
  EXPECT_LT(turns, 1.4) << "searched too long";
  EXPECT_EQ(expect_err("MOVR steps=10"), static_cast<int>(proto::Error::kAlarmLocked));
}

TEST_F(Inputs, ManualSpeedFollowsThePotentiometer) {
  configure_stepper(2000, 20000);
  board->set_adc_millivolts(0, 0);
  expect_ok("MANUAL on");
  EXPECT_EQ(step_rate(), 0.0) << "the pot at 0 must not turn the motor";
  board->set_adc_millivolts(0, 2500);
  board->run_for(avrsim::kCpuHz / 2);
  const double half = step_rate();
  board->set_adc_millivolts(0, 5000);
  board->run_for(avrsim::kCpuHz / 2);
  const double full = step_rate();
  EXPECT_GT(half, 0.0) << transcript();
  EXPECT_GT(full, 1.6 * half) << "speed proportional to the pot";
  EXPECT_LE(full, 2000 * 1.01) << "never above max_speed";
  expect_ok("MANUAL off");
  EXPECT_TRUE(run_until_still(0.2, 2.0)) << "still turning after MANUAL off";
}

}  // namespace
}  // namespace simavr_test
