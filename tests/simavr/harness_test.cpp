// The harness itself, on probe/probe.c instead of the firmware: PWM on ENA/ENB read from
// Timer2 even while PORTD is written, coil steps through the real I/O port, UART both ways,
// and hang() ending in a watchdog reset that the chip reports in MCUSR.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <memory>

#include "simavr/signals.h"
#include "simavr/simulated_board.h"
#include "simavr/wire_console.h"

namespace {

using avrsim::SimulatedBoard;

class Harness : public ::testing::Test {
 protected:
  void SetUp() override {
#ifndef SCANNER_PROBE_ELF
    GTEST_SKIP() << "avr-gcc not found: the probe image was not built";
#else
    board = std::make_unique<SimulatedBoard>(SCANNER_PROBE_ELF);
    console = std::make_unique<avrsim::WireConsole>(*board);
    board->on_coils([this](uint64_t cycle, uint8_t coils) { steps.on_coils(cycle, coils); });
    board->on_edge([this](const avrsim::PinEdge& e) {
      ena.on_edge(e);
      enb.on_edge(e);
    });
#endif
  }
  std::unique_ptr<SimulatedBoard> board;
  std::unique_ptr<avrsim::WireConsole> console;
  avrsim::StepCounter steps;
  avrsim::DutyMeter ena{avrsim::Output::kEna};
  avrsim::DutyMeter enb{avrsim::Output::kEnb};
};

TEST_F(Harness, ReadsTimer2PwmOnEnaAndEnbWhilePortDIsWritten) {
  board->run_for(SimulatedBoard::cycles_of(0.01));
  ena.restart(board->cycle(), board->level(avrsim::Output::kEna));
  enb.restart(board->cycle(), board->level(avrsim::Output::kEnb));
  board->run_for(SimulatedBoard::cycles_of(0.02));
  EXPECT_NEAR(ena.duty(board->cycle()), 64.0 / 256, 0.01);
  EXPECT_NEAR(enb.duty(board->cycle()), 192.0 / 256, 0.01);
  // 7.8 kHz PWM for 20 ms: about 156 periods, two edges each.
  EXPECT_NEAR(static_cast<double>(ena.edges()), 312, 4);
  EXPECT_NEAR(static_cast<double>(enb.edges()), 312, 4);
}

TEST_F(Harness, DecodesCoilStepsWithTheirTimes) {
  board->run_for(SimulatedBoard::cycles_of(0.01));
  EXPECT_EQ(steps.position_half_steps(), 8);
  ASSERT_EQ(steps.steps().size(), 8u);
  // 500 us apart (plus the loop), i.e. about 8000 cycles.
  const uint64_t interval = steps.steps()[5].cycle - steps.steps()[4].cycle;
  EXPECT_NEAR(static_cast<double>(interval), 8000, 100);
  EXPECT_EQ(steps.bad_transitions(), 0u);
}

TEST_F(Harness, UartBytesTakeTheirWireTimeBothWays) {
  const auto banner = console->wait_event("@p", 0.1);
  ASSERT_TRUE(banner) << avrsim::transcript(*console);
  EXPECT_EQ(board->uart_byte_cycles(), 10u * 8 * 17) << "U2X, UBRR 16: 117647 baud";
  board->run_for(SimulatedBoard::cycles_of(0.01));  // past the probe's steps, into its echo loop
  const uint64_t sent = board->cycle();
  console->send_raw("xyz\n");  // the probe echoes what it receives
  const auto echo = console->wait_event("xyz", 0.1);
  ASSERT_TRUE(echo) << avrsim::transcript(*console);
  // Echoed byte by byte: the line end is in after four byte times and out after one more.
  EXPECT_GE(echo->cycle - sent, 5u * board->uart_byte_cycles());
  EXPECT_LT(echo->cycle - sent, 6u * board->uart_byte_cycles()) << avrsim::transcript(*console);
}

TEST_F(Harness, HangEndsInAWatchdogResetSeenInMcusr) {
  const auto first = console->wait_event("@p", 0.1);
  ASSERT_TRUE(first) << avrsim::transcript(*console);
  EXPECT_EQ(first->field("mcusr"), "01") << "PORF";
  board->run_for(SimulatedBoard::cycles_of(0.5));  // kicked: no reset
  EXPECT_EQ(board->reset_count(), 0u);
  const uint64_t hung = board->cycle();
  board->hang();
  const auto second = console->wait_event("@p", 1.0);
  ASSERT_TRUE(second) << "no reset after hang():\n" << avrsim::transcript(*console);
  EXPECT_EQ(board->reset_count(), 1u);
  EXPECT_EQ(board->last_reset_cause(), avrsim::ResetCause::kWatchdog);
  EXPECT_EQ(second->field("mcusr"), "08") << "WDRF";
  const double after_s = static_cast<double>(second->cycle - hung) / avrsim::kCpuHz;
  EXPECT_GT(after_s, 0.2);  // WDTO_250MS
  EXPECT_LT(after_s, 0.4);
  EXPECT_EQ(board->coils(), 0) << "pins float low during reset";
}

TEST_F(Harness, ResetPinIsAnExternalReset) {
  ASSERT_TRUE(console->wait_event("@p", 0.1));
  board->reset();
  const auto second = console->wait_event("@p", 0.1);
  ASSERT_TRUE(second) << avrsim::transcript(*console);
  EXPECT_EQ(board->last_reset_cause(), avrsim::ResetCause::kExternal);
  EXPECT_EQ(second->field("mcusr"), "02") << "EXTRF";
}

TEST_F(Harness, RealtimeModeNeverRunsAheadOfTheWallClock) {
  board->set_realtime(true);
  const auto start = std::chrono::steady_clock::now();
  board->run_for(SimulatedBoard::cycles_of(0.2));
  const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start;
  EXPECT_GE(wall.count(), 0.2 - 0.001) << "simulated time got ahead of wall time";
  EXPECT_GE(board->seconds(), 0.2);
}

}  // namespace
