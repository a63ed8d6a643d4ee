// Coil sequencing on IN1..IN4 (half and full step, both directions, inverted) and the enable
// duties while moving, holding and with outputs off.
#include "stepper.h"

#include <gtest/gtest.h>

#include <vector>

#include "fake_hal.h"
#include "test_board.h"

namespace {

using test::Board;

std::vector<uint8_t> patterns_of_move(Board& b, const std::string& cmd) {
  EXPECT_EQ(b.command(cmd).word, "ok");
  b.wait_event("@done");
  std::vector<uint8_t> out;
  for (const fake_hal::StepEvent& e : fake_hal::take_steps()) out.push_back(e.coils);
  return out;
}

TEST(Stepper, HalfStepSequenceVisitsAllEightPhasesInOrder) {
  Board b;  // the profile's default is half step
  fake_hal::take_steps();
  const std::vector<uint8_t> p = patterns_of_move(b, "MOVR steps=16");
  ASSERT_EQ(p.size(), 16u);
  const uint8_t expected[8] = {0x4, 0x6, 0x2, 0xA, 0x8, 0x9, 0x1, 0x5};  // from phase 1
  for (size_t i = 0; i < p.size(); ++i) EXPECT_EQ(p[i], expected[i % 8]) << "step " << i;
  // Backwards retraces the same phases.
  const std::vector<uint8_t> back = patterns_of_move(b, "MOVR steps=-3");
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back[0], 0x1);
  EXPECT_EQ(back[1], 0x9);
  EXPECT_EQ(back[2], 0x8);
}

TEST(Stepper, FullStepUsesTheFourTwoCoilPhases) {
  Board b;
  ASSERT_EQ(b.command("SET step_mode=1").word, "ok");
  fake_hal::take_steps();
  const std::vector<uint8_t> p = patterns_of_move(b, "MOVR steps=8");
  const uint8_t expected[4] = {0x6, 0xA, 0x9, 0x5};
  ASSERT_EQ(p.size(), 8u);
  for (size_t i = 0; i < p.size(); ++i) EXPECT_EQ(p[i], expected[i % 4]) << "step " << i;
}

TEST(Stepper, InvertedDirectionTurnsTheCoilsTheOtherWay) {
  Board b;
  ASSERT_EQ(b.command("SET invert=1").word, "ok");
  fake_hal::take_steps();
  const std::vector<uint8_t> p = patterns_of_move(b, "MOVR steps=2");
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0], 0x1);
  EXPECT_EQ(p[1], 0x9);
  EXPECT_EQ(b.status().num("pos"), 2);  // positions keep their sign
}

TEST(Stepper, EnableDutyIsRunWhileMovingHoldAfterAndZeroWhenOff) {
  Board b;
  EXPECT_EQ(fake_hal::ena(), 0);  // outputs off after reset
  ASSERT_EQ(b.command("MOVR steps=200").word, "ok");
  b.run_ms(20);
  EXPECT_EQ(fake_hal::ena(), 255);
  EXPECT_EQ(fake_hal::enb(), 255);
  b.wait_event("@done");
  EXPECT_EQ(fake_hal::ena(), 96);
  EXPECT_EQ(fake_hal::enb(), 96);
  EXPECT_NE(fake_hal::bridge_inputs(), 0);
  EXPECT_EQ(b.status().get("out"), "on");
  ASSERT_EQ(b.command("OUT off").word, "ok");
  EXPECT_EQ(fake_hal::ena(), 0);
  EXPECT_EQ(fake_hal::bridge_inputs(), 0);
  EXPECT_EQ(b.status().get("out"), "off");
  ASSERT_EQ(b.command("OUT on").word, "ok");
  EXPECT_EQ(fake_hal::ena(), 96);
}

TEST(Stepper, OutputsGoOffAfterTheIdleTimeout) {
  Board b;
  ASSERT_EQ(b.command("SET idle_ms=500").word, "ok");
  ASSERT_EQ(b.command("MOVR steps=10").word, "ok");
  b.wait_event("@done");
  EXPECT_EQ(fake_hal::ena(), 96);
  b.run_ms(400);
  EXPECT_EQ(fake_hal::ena(), 96);
  b.run_ms(200);
  EXPECT_EQ(fake_hal::ena(), 0);
  EXPECT_EQ(b.status().get("out"), "off");
}

}  // namespace
