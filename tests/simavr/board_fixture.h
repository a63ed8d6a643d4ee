// A fresh simulated board running the real turntable.elf for each test, booted, with its coil
// steps and ENA/ENB duty recorded; skips the test when the image was not built.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <string>

#include "simavr/signals.h"
#include "simavr/simulated_board.h"
#include "simavr/wire_console.h"

namespace simavr_test {

class FirmwareTest : public ::testing::Test {
 protected:
  void SetUp() override;

  // Sends a framed command and returns its `ok`; throws (failing the test) with the transcript
  // when the reply is `err` or missing.
  avrsim::ReceivedLine expect_ok(const std::string& command, double timeout_s = 0.5);
  // Sends a framed command and returns the `err` code it must get.
  int expect_err(const std::string& command, double timeout_s = 0.5);
  // Waits for an event; throws with the transcript when it does not come.
  avrsim::ReceivedLine expect_event(const std::string& word, double timeout_s);
  // Stepper in half-step mode with known speed, acceleration and settle time.
  void configure_stepper(int max_speed, int accel, int settle_ms = 50);
  // Runs until no coil pattern has changed for `quiet_s`; false when still moving after max_s.
  bool run_until_still(double quiet_s, double max_s);
  // Everything the board sent, for failure messages.
  std::string transcript() const { return avrsim::transcript(*console); }

  std::unique_ptr<avrsim::SimulatedBoard> board;
  std::unique_ptr<avrsim::WireConsole> console;
  avrsim::StepCounter steps;
  std::unique_ptr<avrsim::DutyMeter> ena;
  std::unique_ptr<avrsim::DutyMeter> enb;
  std::optional<avrsim::ReceivedLine> boot;  // the first @boot
  uint64_t last_coil_change = 0;
};

// Path of the image under test; empty when the cross build was off.
std::string firmware_elf();

// The alarm code of an `@alarm` line (code=), or -1.
int alarm_code(const avrsim::ReceivedLine& line);

}  // namespace simavr_test
