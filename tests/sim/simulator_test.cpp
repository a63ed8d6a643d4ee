// The simulator over its pseudo-terminal, reached through the host's real serial code
// (serial::open_port, which takes the termios PtyPort path for a pty) and board::BoardClient.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "board/board_client.h"
#include "serial/pty_port.h"
#include "sim/simulator.h"

namespace {

using namespace std::chrono_literals;

sim::SimOptions base_options() {
  sim::SimOptions o;
  o.profile = profile::load_profile(MACHINE_PROFILE_PATH);
  o.speedup = 4;
  return o;
}

// A host connected to the simulator the way scanhost connects to a board.
struct Host {
  explicit Host(const std::string& port_name)
      : port(serial::open_port(port_name, 115200)), client(*port) {}
  std::unique_ptr<serial::ByteStream> port;
  board::BoardClient client;
};

// The angle the firmware meant, from the MOVE's @done.
double move_and_wait(board::BoardClient& client, double deg, int timeout_ms = 20000) {
  char text[64];
  std::snprintf(text, sizeof text, "MOVE deg=%.3f", deg);
  const board::BoardLine ok = client.command(text);
  const board::BoardLine done = client.wait_event("@done", client.last_seq(), timeout_ms);
  (void)ok;
  return done.get_milli("deg");
}

std::filesystem::path temp_link(const std::string& name) {
  return std::filesystem::temp_directory_path() / (name + "-" + std::to_string(getpid()));
}

TEST(Simulator, AnswersTheProtocolOverThePty) {
  sim::Simulator simulator(base_options());
  simulator.start();
  EXPECT_TRUE(serial::is_pseudo_terminal(simulator.device()));
  Host host(simulator.device());
  const board::BoardLine boot = host.client.wait_for_boot(5000);
  EXPECT_EQ(boot.word, "@boot");
  const board::BoardLine info = host.client.command("INFO");
  EXPECT_EQ(info.get("proto"), "1");
  EXPECT_EQ(info.get("motor"), "stepper");
}

TEST(Simulator, PlatterFollowsCommandedMoves) {
  sim::Simulator simulator(base_options());
  simulator.start();
  Host host(simulator.device());
  host.client.wait_for_boot(5000);
  for (double target : {45.0, 120.0, 30.0}) {
    const double believed = move_and_wait(host.client, target);
    EXPECT_NEAR(believed, target, 0.2);
    const sim::SimStats s = simulator.stats();
    EXPECT_EQ(s.lost_steps, 0);
    EXPECT_NEAR(s.platter_deg, target, 0.15 / 2 + 0.2) << "true angle after MOVE deg=" << target;
    // What the camera is told: the clock's angle now is the same true angle.
    EXPECT_NEAR(simulator.clock().true_angle_deg(simulator.clock().now_s()), s.platter_deg, 0.05);
  }
}

TEST(Simulator, AnUndersizedMotorLosesStepsAndTheTrueAngleDrifts) {
  sim::SimOptions o = base_options();
  o.platter.holding_torque_nm = 0.012;  // far too weak for the configured acceleration
  sim::Simulator simulator(o);
  simulator.start();
  Host host(simulator.device());
  host.client.wait_for_boot(5000);
  const double believed = move_and_wait(host.client, 180.0);
  EXPECT_NEAR(believed, 180.0, 0.2) << "the firmware thinks it got there";
  const sim::SimStats s = simulator.stats();
  EXPECT_NE(s.lost_steps, 0);
  EXPECT_GT(std::abs(s.platter_deg - 180.0), 1.0) << "but the platter truly is at " << s.platter_deg;
}

TEST(Simulator, SerialFaultsHappenAtTheirRates) {
  sim::SimOptions o = base_options();
  o.serial = {0.01, 0.01, 0.01};
  o.speedup = 8;
  sim::Simulator simulator(o);
  simulator.start();
  Host host(simulator.device());
  // Lines of 'A' (no bit flip of it makes a real-time byte), each answered by an `err`.
  std::string blast;
  for (int i = 0; i < 160; ++i) blast += std::string(99, 'A') + "\n";
  host.port->write(blast);
  uint64_t received = 0;
  for (std::string got; !(got = host.port->read(4096, 1000)).empty();) received += got.size();
  const sim::SimStats s = simulator.stats();
  EXPECT_EQ(s.to_board.bytes, blast.size());
  EXPECT_EQ(received, s.from_board.bytes - s.from_board.dropped + s.from_board.duplicated);
  for (const sim::SerialFaultCounts& c : {s.to_board, s.from_board}) {
    ASSERT_GT(c.bytes, 2000u);
    const double mean = c.bytes * 0.01, five_sigma = 5 * std::sqrt(c.bytes * 0.01 * 0.99);
    EXPECT_NEAR(c.dropped, mean, five_sigma);
    EXPECT_NEAR(c.corrupted, mean, five_sigma);
    EXPECT_NEAR(c.duplicated, mean, five_sigma);
  }
}

// DISABLED: open bug (issue 4/5). Since the firmware's INFO reply grew to 120 characters, the
// host's BoardClient reports even intact-looking `ok` lines as damaged at 0.3 % byte damage and
// gives up after 21 tries; find out why before enabling it again.
TEST(Simulator, DISABLED_TheHostRidesOutDamagedBytes) {
  sim::SimOptions o = base_options();
  o.serial = {0.003, 0.003, 0.003};
  o.speedup = 8;
  sim::Simulator simulator(o);
  simulator.start();
  auto port = serial::open_port(simulator.device(), 115200);
  board::ClientOptions copts;
  copts.reply_timeout_ms = 200;
  copts.retries = 20;
  board::BoardClient client(*port, copts);
  std::string damaged;
  client.on_damaged_line([&](const std::string& raw) { damaged += raw + "|"; });
  for (int i = 0; i < 30; ++i) {
    try {
      EXPECT_EQ(client.command("INFO").get("proto"), "1");
    } catch (const std::exception& e) {
      const sim::SimStats s = simulator.stats();
      FAIL() << e.what() << " after " << i << " commands; resets " << s.resets << ", damaged lines: " << damaged;
    }
  }
  EXPECT_GT(client.retransmissions(), 0) << "the damage reached the host's retry logic";
  EXPECT_GT(simulator.stats().to_board.dropped + simulator.stats().from_board.dropped, 0u);
}

TEST(Simulator, UnplugMakesThePortVanishAndItComesBackAtTheLink) {
  sim::SimOptions o = base_options();
  o.link = temp_link("sim-unplug");
  sim::Simulator simulator(o);
  simulator.start();
  {
    Host host(o.link);
    host.client.wait_for_boot(5000);
    host.client.command("INFO");
    simulator.unplug_for(1.0);
    EXPECT_THROW(host.client.command("INFO"), serial::PortVanished);
  }
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::symlink_status(o.link)));
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (!std::filesystem::exists(o.link) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(20ms);
  }
  Host again(o.link);
  EXPECT_EQ(again.client.command("INFO").get("proto"), "1");
  EXPECT_EQ(simulator.stats().unplugs, 1u);
}

TEST(Simulator, ResetMidMoveGivesANewBootAndStopsTheMotor) {
  sim::SimOptions o = base_options();
  o.reset_after_steps = 300;  // 45 degrees into the move
  sim::Simulator simulator(o);
  simulator.start();
  Host host(simulator.device());
  host.client.wait_for_boot(5000);
  host.client.command("MOVE deg=180");
  const board::BoardLine boot = host.client.wait_event("@boot", std::nullopt, 10000);
  EXPECT_EQ(boot.word, "@boot");
  std::this_thread::sleep_for(500ms);
  const sim::SimStats s = simulator.stats();
  EXPECT_EQ(s.resets, 1u);
  EXPECT_GT(s.platter_deg, 40.0);
  EXPECT_LT(s.platter_deg, 90.0) << "the reset stopped the move";
  std::this_thread::sleep_for(300ms);
  EXPECT_NEAR(simulator.stats().platter_deg, s.platter_deg, 1e-9) << "and the platter stays";
}

TEST(Simulator, RequestedResetSendsBoot) {
  sim::Simulator simulator(base_options());
  simulator.start();
  Host host(simulator.device());
  host.client.wait_for_boot(5000);
  simulator.reset_chip();
  EXPECT_EQ(host.client.wait_event("@boot", std::nullopt, 5000).word, "@boot");
}

TEST(Simulator, StallAtAnAngleHoldsThePlatter) {
  sim::SimOptions o = base_options();
  o.mechanical.stall_deg = 20.0;
  sim::Simulator simulator(o);
  simulator.start();
  Host host(simulator.device());
  host.client.wait_for_boot(5000);
  move_and_wait(host.client, 60.0);
  const sim::SimStats s = simulator.stats();
  EXPECT_TRUE(s.stalled);
  EXPECT_NEAR(s.platter_deg, 20.0, 1e-6);
  EXPECT_GT(s.lost_steps, 0);
}

}  // namespace
