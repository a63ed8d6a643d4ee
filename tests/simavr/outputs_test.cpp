// What the real turntable.elf does with the bridge between and during moves: ENA/ENB PWM at
// run duty while moving and hold duty at rest, OUT off, the idle timeout, and the feed hold
// (`!`) and resume (`~`) real-time bytes.
#include <cstdlib>

#include "board_fixture.h"
#include "protocol/codes.h"

namespace simavr_test {
namespace {

class Outputs : public FirmwareTest {
 protected:
  // ENA and ENB duty over the next `seconds`.
  std::pair<double, double> duty_over(double seconds) {
    ena->restart(board->cycle(), board->level(avrsim::Output::kEna));
    enb->restart(board->cycle(), board->level(avrsim::Output::kEnb));
    board->run_for(avrsim::SimulatedBoard::cycles_of(seconds));
    return {ena->duty(board->cycle()), enb->duty(board->cycle())};
  }
  std::string state() {
    console->send_raw(std::string(1, proto::kRealtimeStatus));
    const auto status = console->wait_event("@status", 0.05);
    return status && status->field("state") ? *status->field("state") : "(no @status)";
  }
};

TEST_F(Outputs, RunDutyWhileMovingHoldDutyAtRest) {
  configure_stepper(2000, 20000);
  expect_ok("SET run_duty=200");
  expect_ok("SET hold_duty=64");
  expect_ok("MOVR steps=2000");
  board->run_for(avrsim::SimulatedBoard::cycles_of(0.2));
  const auto moving = duty_over(0.3);
  EXPECT_NEAR(moving.first, 200.0 / 255, 0.02) << "ENA while moving";
  EXPECT_NEAR(moving.second, 200.0 / 255, 0.02) << "ENB while moving";
  expect_event("@done", 2.0);
  const auto holding = duty_over(0.1);
  EXPECT_NEAR(holding.first, 64.0 / 255, 0.02) << "ENA holding";
  EXPECT_NEAR(holding.second, 64.0 / 255, 0.02) << "ENB holding";
  EXPECT_NE(board->coils(), 0) << "holding keeps a phase energised";
}

TEST_F(Outputs, OutOffFreesTheMotorAndOutOnHoldsIt) {
  configure_stepper(2000, 20000);
  expect_ok("SET hold_duty=96");
  expect_ok("MOVR steps=20");
  expect_event("@done", 1.0);
  expect_ok("OUT off");
  const auto off = duty_over(0.05);
  EXPECT_EQ(off.first, 0.0);
  EXPECT_EQ(off.second, 0.0);
  expect_ok("OUT on");
  const auto on = duty_over(0.05);
  EXPECT_NEAR(on.first, 96.0 / 255, 0.02);
  EXPECT_EQ(std::abs(steps.position_half_steps()), 20) << "OUT must not step";
}

TEST_F(Outputs, IdleTimeoutTurnsTheBridgeOff) {
  configure_stepper(2000, 20000);
  expect_ok("SET hold_duty=96");
  expect_ok("SET idle_ms=200");
  expect_ok("MOVR steps=20");
  expect_event("@done", 1.0);
  EXPECT_GT(duty_over(0.05).first, 0.3) << "holding right after the move";
  board->run_for(avrsim::SimulatedBoard::cycles_of(0.2));
  const auto idle = duty_over(0.05);
  EXPECT_EQ(idle.first, 0.0) << "ENA after idle_ms";
  EXPECT_EQ(idle.second, 0.0) << "ENB after idle_ms";
}

TEST_F(Outputs, FeedHoldDeceleratesAndResumeFinishesTheMove) {
  configure_stepper(2000, 8000);
  const uint16_t seq = console->send("MOVR steps=3000");
  ASSERT_TRUE(console->wait_reply(seq, 0.05)) << transcript();
  board->run_for(avrsim::SimulatedBoard::cycles_of(0.5));
  const size_t at_hold = steps.steps().size();
  console->send_raw(std::string(1, proto::kRealtimeStop));
  ASSERT_TRUE(run_until_still(0.2, 2.0)) << "still moving after '!'";
  const size_t ramp = steps.steps().size() - at_hold;
  EXPECT_GT(ramp, 150u) << "halted instead of decelerating (v^2/2a = 250 steps)";
  EXPECT_LT(ramp, 350u);
  EXPECT_EQ(state(), "hold");
  EXPECT_FALSE(console->wait_event("@done", 0.05)) << "a held move is not done";
  console->send_raw(std::string(1, proto::kRealtimeResume));
  const avrsim::ReceivedLine done = expect_event("@done", 3.0);
  EXPECT_EQ(done.line.seq, seq);
  EXPECT_EQ(done.field("pos"), "3000") << done.raw;
  EXPECT_EQ(std::abs(steps.position_half_steps()), 3000);
  EXPECT_EQ(steps.bad_transitions(), 0u);
}

}  // namespace
}  // namespace simavr_test
