#include "board_fixture.h"

#include <fstream>
#include <stdexcept>

namespace simavr_test {

std::string firmware_elf() {
#ifdef SCANNER_FIRMWARE_ELF
  return SCANNER_FIRMWARE_ELF;
#else
  return "";
#endif
}

int alarm_code(const avrsim::ReceivedLine& line) {
  const std::optional<std::string> code = line.field("code");
  return code ? std::stoi(*code) : -1;
}

void FirmwareTest::SetUp() {
  const std::string elf = firmware_elf();
  if (elf.empty())
    GTEST_SKIP() << "the AVR cross build is off (no avr-g++): no turntable.elf to run";
  if (!std::ifstream(elf).good()) GTEST_SKIP() << "turntable.elf not built yet: " << elf;
  board = std::make_unique<avrsim::SimulatedBoard>(elf);
  console = std::make_unique<avrsim::WireConsole>(*board);
  ena = std::make_unique<avrsim::DutyMeter>(avrsim::Output::kEna);
  enb = std::make_unique<avrsim::DutyMeter>(avrsim::Output::kEnb);
  board->on_coils([this](uint64_t cycle, uint8_t coils) {
    steps.on_coils(cycle, coils);
    last_coil_change = cycle;
  });
  board->on_edge([this](const avrsim::PinEdge& edge) {
    ena->on_edge(edge);
    enb->on_edge(edge);
  });
  boot = console->wait_event("@boot", 0.5);
  ASSERT_TRUE(boot) << "no @boot within 0.5 s of power-on; received:\n" << transcript();
}

avrsim::ReceivedLine FirmwareTest::expect_ok(const std::string& command, double timeout_s) {
  const std::optional<avrsim::ReceivedLine> reply = console->command(command, timeout_s);
  if (!reply || reply->word() != "ok") {
    throw std::runtime_error("'" + command + "' got " +
                             (reply ? "'" + reply->raw + "'" : "no reply") + "; received:\n" +
                             transcript());
  }
  return *reply;
}

int FirmwareTest::expect_err(const std::string& command, double timeout_s) {
  const std::optional<avrsim::ReceivedLine> reply = console->command(command, timeout_s);
  if (!reply || reply->word() != "err" || !reply->field("code")) {
    throw std::runtime_error("'" + command + "' should be refused, got " +
                             (reply ? "'" + reply->raw + "'" : "no reply") + "; received:\n" +
                             transcript());
  }
  return std::stoi(*reply->field("code"));
}

avrsim::ReceivedLine FirmwareTest::expect_event(const std::string& word, double timeout_s) {
  const std::optional<avrsim::ReceivedLine> event = console->wait_event(word, timeout_s);
  if (!event) {
    throw std::runtime_error("no " + word + " within " + std::to_string(timeout_s) +
                             " s; received:\n" + transcript());
  }
  return *event;
}

void FirmwareTest::configure_stepper(int max_speed, int accel, int settle_ms) {
  expect_ok("SET motor=0");
  expect_ok("SET step_mode=2");
  expect_ok("SET max_speed=" + std::to_string(max_speed));
  expect_ok("SET accel=" + std::to_string(accel));
  expect_ok("SET settle_ms=" + std::to_string(settle_ms));
}

bool FirmwareTest::run_until_still(double quiet_s, double max_s) {
  const uint64_t quiet = avrsim::SimulatedBoard::cycles_of(quiet_s);
  const uint64_t end = board->cycle() + avrsim::SimulatedBoard::cycles_of(max_s);
  while (board->cycle() < end) {
    board->run_for(quiet / 4);
    if (board->cycle() - last_coil_change >= quiet) return true;
  }
  return false;
}

}  // namespace simavr_test
