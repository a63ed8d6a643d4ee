// The real-binary mode: this tree's turntable.elf in simavr behind the simulator's pty, reached
// through the host's real serial code (the termios PtyPort path) and board::BoardClient. Its
// L298N pins (IN1..IN4, ENA/ENB) turn the same simulated platter as the host-built core does.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "board/board_client.h"
#include "sim/simulator.h"
#include "sim_host.h"

namespace {

using namespace std::chrono_literals;

class RealBinaryMode : public ::testing::Test {
 protected:
  void SetUp() override {
    elf_ = FIRMWARE_ELF_PATH;
    if (elf_.empty() || !std::filesystem::exists(elf_)) {
      GTEST_SKIP() << "no firmware image (turntable.elf: needs avr-gcc) or no libsimavr";
    }
  }
  sim::SimOptions options() const {
    sim::SimOptions o;
    o.profile = profile::load_profile(MACHINE_PROFILE_PATH);
    o.firmware_elf = elf_;
    o.speedup = 2;
    return o;
  }
  std::string elf_;
};

using sim_test::Host;

TEST_F(RealBinaryMode, MovesThePlatterToTheCommandedAngle) {
  sim::Simulator simulator(options());
  simulator.start();
  Host host(simulator.device());
  host.client.wait_for_boot(5000);
  EXPECT_EQ(host.client.command("INFO").get("proto"), "1");
  for (double target : {60.0, 15.0}) {
    char move[32];
    std::snprintf(move, sizeof move, "MOVE deg=%.3f", target);
    host.client.command(move);
    const board::BoardLine done = host.client.wait_event("@done", host.client.last_seq(), 20000);
    EXPECT_NEAR(done.get_milli("deg"), target, 0.2);
    const sim::SimStats s = simulator.stats();
    EXPECT_EQ(s.lost_steps, 0);
    EXPECT_NEAR(s.platter_deg, target, 0.3) << "the true angle after the real firmware's move";
    EXPECT_NE(s.commanded_steps, 0);
  }
}

// D6 pulled low mid-move: the real firmware stops the platter, reports alarm 1 and refuses
// CLEAR until the button is released.
TEST_F(RealBinaryMode, EstopStopsTheMoveAndIsReported) {
  sim::Simulator simulator(options());
  simulator.start();
  Host host(simulator.device());
  host.client.wait_for_boot(5000);
  sim_test::expect_estop_stops_the_move(simulator, host, 500ms);
}

// The chip's EEPROM in a file: a SAVE is there when the simulator starts again.
TEST_F(RealBinaryMode, EepromSettingsSurviveARestart) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                     ("sim-avr-eeprom-" + std::to_string(::getpid()) + ".bin");
  std::filesystem::remove(file);
  sim::SimOptions o = options();
  o.eeprom_file = file.string();
  {
    sim::Simulator simulator(o);
    simulator.start();
    Host host(simulator.device());
    host.client.wait_for_boot(5000);
    host.client.command("SET settle_ms=321");
    host.client.command("SAVE");
  }
  {
    sim::Simulator simulator(o);
    simulator.start();
    Host host(simulator.device());
    host.client.wait_for_boot(5000);
    EXPECT_EQ(host.client.command("GET settle_ms").get("settle_ms"), "321");
  }
  std::filesystem::remove(file);
}

}  // namespace
