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
#include "sim/simulator.h"
#include "sim_host.h"

namespace {

using namespace std::chrono_literals;

sim::SimOptions base_options() {
  sim::SimOptions o;
  o.profile = profile::load_profile(MACHINE_PROFILE_PATH);
  o.speedup = 4;
  return o;
}

using sim_test::Host;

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
  EXPECT_GT(std::abs(s.platter_deg - 180.0), 1.0)
      << "but the platter truly is at " << s.platter_deg;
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

// 0.1 % of the bytes dropped, as many corrupted, as many duplicated, both ways: commands and
// 120-character INFO replies get through after retries. (At 0.3 % each, 0.9 % of the bytes, the
// injector is exact but a 121-byte reply and its 15-byte command survive together only about
// 30 % of the time, so that now and then all 21 tries of a command failed (about one run of 30
// commands in four, here); every line the host rejected carried a real fault, a flipped bit such
// as '8' -> '<', a lost or doubled letter, or a lost line end.)
TEST(Simulator, TheHostRidesOutDamagedBytes) {
  sim::SimOptions o = base_options();
  o.serial = {0.001, 0.001, 0.001};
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
  for (int i = 0; i < 40; ++i) {
    try {
      EXPECT_EQ(client.command("INFO").get("proto"), "1");
    } catch (const std::exception& e) {
      const sim::SimStats s = simulator.stats();
      FAIL() << e.what() << " after " << i << " commands; resets " << s.resets
             << ", damaged lines: " << damaged;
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

// The e-stop button, pressed through the API mid-move: the firmware stops at once, reports
// alarm 1 and refuses CLEAR until the button is released.
TEST(Simulator, EstopStopsTheMoveAndIsReported) {
  sim::Simulator simulator(base_options());
  simulator.start();
  Host host(simulator.device());
  host.client.wait_for_boot(5000);
  sim_test::expect_estop_stops_the_move(simulator, host, 300ms);
}

// The scheduled press (--estop-at): the alarm comes at its simulated time, the button is
// released after estop_for_s and CLEAR is accepted again.
TEST(Simulator, ScheduledEstopPressesAndReleasesTheButton) {
  sim::SimOptions o = base_options();
  o.estop_at_s = {1.0};
  o.estop_for_s = 0.5;
  sim::Simulator simulator(o);
  simulator.start();
  Host host(simulator.device());
  host.client.wait_for_boot(5000);
  const board::BoardLine alarm = host.client.wait_event("@alarm", std::nullopt, 5000);
  EXPECT_EQ(alarm.get_int("code"), 1) << alarm.raw;
  EXPECT_GE(simulator.stats().time_s, 1.0);
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (simulator.stats().estop && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(20ms);
  EXPECT_FALSE(simulator.stats().estop) << "released after 0.5 s";
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(host.client.command("CLEAR").word, "ok");
}

// --eeprom FILE: what SAVE wrote is there after a restart of the simulator.
TEST(Simulator, EepromSettingsSurviveARestart) {
  const std::filesystem::path file = temp_link("sim-eeprom") += ".bin";
  std::filesystem::remove(file);
  sim::SimOptions o = base_options();
  o.eeprom_file = file.string();
  {
    sim::Simulator simulator(o);
    simulator.start();
    Host host(simulator.device());
    host.client.wait_for_boot(5000);
    EXPECT_NE(host.client.command("GET settle_ms").get("settle_ms"), "123");
    host.client.command("SET settle_ms=123");
    host.client.command("SAVE");
  }
  ASSERT_EQ(std::filesystem::file_size(file), 1024u);
  {
    sim::Simulator simulator(o);
    simulator.start();
    Host host(simulator.device());
    const board::BoardLine boot = host.client.wait_for_boot(5000);
    EXPECT_EQ(host.client.command("GET settle_ms").get("settle_ms"), "123") << "after " << boot.raw;
  }
  o.eeprom_file = (std::filesystem::temp_directory_path() / "no-such-dir" / "eeprom.bin").string();
  EXPECT_THROW(sim::Simulator{o}, std::runtime_error) << "a path that cannot be written";
  std::filesystem::remove(file);
}

// Opening the pty resets the chip as DTR resets a UNO: every client gets its own @boot; without
// reset_on_open the clients find the board running (its power-on banner went to nobody).
TEST(Simulator, EachClientThatOpensThePortGetsABootBanner) {
  for (bool reset_on_open : {true, false}) {
    SCOPED_TRACE(reset_on_open ? "reset on open" : "no reset on open");
    sim::SimOptions o = base_options();
    o.reset_on_open = reset_on_open;
    sim::Simulator simulator(o);
    simulator.start();
    std::this_thread::sleep_for(100ms);  // the power-on banner goes out to nobody
    for (int client = 0; client < 2; ++client) {
      {
        Host host(simulator.device());
        if (reset_on_open) {
          EXPECT_EQ(host.client.wait_for_boot(5000).word, "@boot") << "client " << client;
        } else {
          EXPECT_THROW(host.client.wait_for_boot(1000), board::ProtocolError)
              << "client " << client;
        }
        EXPECT_EQ(host.client.command("INFO").get("proto"), "1");
      }
      std::this_thread::sleep_for(50ms);  // a close and an open within one look count as one
    }
    EXPECT_EQ(simulator.stats().connections, 2u);
    EXPECT_EQ(simulator.stats().resets, 0u) << "connections are not counted as fault resets";
  }
}

// stop() right after start(), before the loop's thread has begun, still ends it (it once ran
// on, and scanhost sim hung in join() on a SIGTERM right after start-up).
TEST(Simulator, StopRightAfterStartEndsTheLoop) {
  for (int i = 0; i < 50; ++i) {
    sim::Simulator simulator(base_options());
    simulator.start();
    simulator.stop();
    const double t = simulator.stats().time_s;
    std::this_thread::sleep_for(2ms);
    ASSERT_EQ(simulator.stats().time_s, t) << "the loop still runs after stop(), round " << i;
  }
}

}  // namespace
