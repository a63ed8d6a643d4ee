// Moves of the real turntable.elf, checked against what it actually did on IN1..IN4: step
// counts and sequences decoded from the coil edges, the `@done` after the settle time, STOP's
// deceleration.
#include <cmath>
#include <cstdlib>

#include "board_fixture.h"

namespace simavr_test {
namespace {

class Motion : public FirmwareTest {};

constexpr double kCyclesPerMs = avrsim::kCpuHz / 1000.0;

TEST_F(Motion, MoveSendsDoneAfterTheStepsAndTheSettleTime) {
  configure_stepper(2000, 20000, 100);
  const uint16_t seq = console->send("MOVE steps=400");
  const auto ok = console->wait_reply(seq, 0.05);
  ASSERT_TRUE(ok && ok->word() == "ok") << "MOVE must be answered before it moves:\n"
                                        << transcript();
  const avrsim::ReceivedLine done = expect_event("@done", 2.0);
  EXPECT_EQ(done.line.seq, seq) << done.raw;
  EXPECT_EQ(done.field("pos"), "400") << done.raw;

  // The coils went through 400 adjacent half-step phases, none skipped, then stood still.
  EXPECT_EQ(std::abs(steps.position_half_steps()), 400);
  EXPECT_EQ(steps.steps().size(), 400u);
  EXPECT_EQ(steps.bad_transitions(), 0u);
  for (const auto& step : steps.steps())
    ASSERT_EQ(std::abs(step.half_steps), 1) << "half-step mode";
  const uint64_t last_step = steps.steps().back().cycle;
  EXPECT_GE(done.cycle - last_step, 100 * kCyclesPerMs) << "@done before the settle time";
  EXPECT_LE(done.cycle - last_step, 130 * kCyclesPerMs) << "@done long after the settle time";
  ASSERT_TRUE(run_until_still(0.3, 0.5));
  EXPECT_EQ(steps.steps().size(), 400u) << "steps after @done";

  // Back to 0: the same number of steps the other way.
  expect_ok("MOVE steps=0");
  expect_event("@done", 2.0);
  EXPECT_EQ(steps.position_half_steps(), 0);
  EXPECT_EQ(steps.bad_transitions(), 0u);
}

TEST_F(Motion, FullStepModeEnergisesTwoPhasesPerStep) {
  configure_stepper(1000, 10000);
  expect_ok("SET step_mode=1");
  expect_ok("MOVR steps=50");
  const avrsim::ReceivedLine done = expect_event("@done", 2.0);
  EXPECT_EQ(done.field("pos"), "50") << done.raw;
  EXPECT_EQ(steps.steps().size(), 50u);
  EXPECT_EQ(std::abs(steps.position_half_steps()), 100);
  for (const auto& step : steps.steps())
    ASSERT_EQ(std::abs(step.half_steps), 2) << "full-step mode";
}

TEST_F(Motion, MoveByDegreesRoundsToTheNearestStep) {
  configure_stepper(4000, 40000);
  const auto rev = expect_ok("GET steps_rev");
  const auto pinion = expect_ok("GET gear_motor");
  const auto ring = expect_ok("GET gear_platter");
  ASSERT_TRUE(rev.field("steps_rev") && pinion.field("gear_motor") && ring.field("gear_platter"))
      << transcript();
  // Half-steps per platter turn, through the gear ratio.
  const double per_turn = 2.0 * std::stoi(*rev.field("steps_rev")) *
                          std::stoi(*ring.field("gear_platter")) /
                          std::stoi(*pinion.field("gear_motor"));
  expect_ok("MOVE deg=12.5");
  const avrsim::ReceivedLine done = expect_event("@done", 3.0);
  const long expected = std::lround(per_turn * 12.5 / 360.0);
  EXPECT_EQ(std::abs(steps.position_half_steps()), expected);
  EXPECT_EQ(done.field("pos"), std::to_string(expected)) << done.raw;
  ASSERT_TRUE(done.field("deg")) << done.raw;
  EXPECT_NEAR(done.line.get_milli("deg"), expected * 360.0 / per_turn, 0.0015) << done.raw;
}

TEST_F(Motion, StopDeceleratesInsteadOfHalting) {
  constexpr int kSpeed = 2000, kAccel = 4000;
  configure_stepper(kSpeed, kAccel);
  expect_ok("MOVR steps=20000");
  board->run_for(avrsim::SimulatedBoard::cycles_of(1.0));  // the ramp takes 0.5 s
  const size_t before_stop = steps.steps().size();
  ASSERT_GT(before_stop, 100u) << "not moving:\n" << transcript();
  const uint64_t cruise = steps.steps().back().cycle - steps.steps()[before_stop - 11].cycle;
  EXPECT_NEAR(cruise / 10.0, avrsim::kCpuHz / double(kSpeed),
              avrsim::kCpuHz / double(kSpeed) * 0.05)
      << "cruise interval at max_speed";
  expect_ok("STOP");
  ASSERT_TRUE(run_until_still(0.3, 3.0));
  const size_t after = steps.steps().size() - before_stop;
  // v^2 / (2 a) = 500 steps to stop from full speed; an instant halt would be ~0.
  EXPECT_GT(after, 350u) << "stopped too abruptly";
  EXPECT_LT(after, 650u) << "did not decelerate at the configured rate";
  EXPECT_LT(std::abs(steps.position_half_steps()), 20000) << "STOP did not stop the move";
  // The last intervals are much longer than the cruise interval: the motor slowed down.
  const auto& s = steps.steps();
  EXPECT_GT(s.back().cycle - s[s.size() - 2].cycle, 3 * avrsim::kCpuHz / kSpeed);
  // The stopped move still ends with @done at the position where it stopped.
  const auto done = console->wait_event("@done", 0.5);
  ASSERT_TRUE(done) << transcript();
  EXPECT_EQ(done->field("pos"), std::to_string(std::abs(steps.position_half_steps())));
}

TEST_F(Motion, SpinRunsAtTheCommandedRpmAndReportsPosition) {
  configure_stepper(4000, 8000);
  expect_ok("SET pos_ms=100");
  const auto info = expect_ok("INFO");
  ASSERT_TRUE(info.field("rev_num") && info.field("rev_den")) << info.raw;
  const double per_turn = std::stod(*info.field("rev_num")) / std::stod(*info.field("rev_den"));
  const auto spin = expect_ok("SPIN rpm=10");
  const double speed = per_turn * 10 / 60;  // steps/s
  EXPECT_EQ(spin.field("speed"), std::to_string(std::lround(speed))) << spin.raw;
  board->run_for(avrsim::SimulatedBoard::cycles_of(1.0));  // past the ramp (0.05 s)
  const size_t from = steps.steps().size();
  const uint64_t start = board->cycle();
  board->run_for(avrsim::SimulatedBoard::cycles_of(1.0));
  const auto& s = steps.steps();
  const double rate =
      (s.size() - from - 1) * double(avrsim::kCpuHz) / (s.back().cycle - s[from].cycle);
  EXPECT_NEAR(rate, speed, speed * 0.01) << "step rate on IN1..IN4 while spinning";
  // @pos every 100 ms with the position the coils show (the line left the board ~8 ms earlier).
  int reports = 0;
  for (const auto& line : console->lines()) {
    if (line.word() != "@pos" || line.cycle < start) continue;
    ++reports;
    size_t stepped = 0;
    while (stepped < s.size() && s[stepped].cycle <= line.cycle) ++stepped;
    const long pos = std::stol(line.field("pos").value_or("0"));
    EXPECT_NEAR(pos, static_cast<double>(stepped), speed * 0.02) << line.raw;
  }
  EXPECT_GE(reports, 9);
  EXPECT_LE(reports, 11);
  expect_ok("STOP");
  EXPECT_TRUE(run_until_still(0.2, 2.0)) << "still spinning after STOP";
}

}  // namespace
}  // namespace simavr_test
