#include "capture/turntable.h"

#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <memory>
#include <sstream>

#include "fake_turntable.h"

namespace {

// What the default logger writes while this lives.
class LogCapture {
 public:
  LogCapture() : sink_(std::make_shared<spdlog::sinks::ostream_sink_mt>(text_)) {
    spdlog::default_logger()->sinks().push_back(sink_);
  }
  ~LogCapture() {
    auto& sinks = spdlog::default_logger()->sinks();
    sinks.erase(std::remove(sinks.begin(), sinks.end(), sink_), sinks.end());
  }
  std::string text() const { return text_.str(); }

 private:
  std::ostringstream text_;
  std::shared_ptr<spdlog::sinks::ostream_sink_mt> sink_;
};

constexpr const char* kNotHomedWarning = "did not start at the home switch";

capture::TurntableOptions fast() {
  capture::TurntableOptions options;
  options.boot_timeout_ms = 50;
  options.move_timeout_ms = 3000;
  options.status_poll_ms = 100;
  options.reconnect_timeout_ms = 2000;
  options.client.reply_timeout_ms = 30;
  options.client.retries = 6;
  return options;
}

TEST(Turntable, MovesToAbsoluteAnglesAndReportsThem) {
  fakes::FakeTurntable board;
  capture::Turntable turntable(fakes::fake_link(board), fast());
  EXPECT_EQ(turntable.connect(), "fw=fake-1.0 proto=1");
  EXPECT_NEAR(turntable.move_to(90), 90, 1e-9);
  EXPECT_NEAR(board.true_angle(), 90, 1e-9) << "the move is over when @done arrives";
  EXPECT_NEAR(turntable.move_to(-45.5), -45.5, 1e-9);
  EXPECT_EQ(turntable.reconnects(), 0);
}

TEST(Turntable, FirmwareResetIsNoticedAndTheTableReHomed) {
  fakes::FakeTurntable board;
  board.reset_at_command = 4;  // INFO, SESSION, MOVE, MOVE, then this MOVE resets the board
  LogCapture log;
  capture::Turntable turntable(fakes::fake_link(board), fast());
  turntable.connect();
  turntable.move_to(10);
  turntable.move_to(20);
  EXPECT_NEAR(turntable.move_to(30), 30, 1e-9);
  EXPECT_NEAR(board.true_angle(), 30, 1e-9) << "after a reset the angle must come from a new home";
  EXPECT_EQ(turntable.firmware_resets(), 1);
  EXPECT_NE(log.text().find(kNotHomedWarning), std::string::npos)
      << "the first shots counted from where the table stood, the rest count from the switch";
}

// --home was asked, but the port vanished during that first homing and the board came back
// fresh: it homes again, and the scan did start at the switch.
TEST(Turntable, FirstHomingCutShortIsNotTakenForAScanWithoutHome) {
  fakes::FakeTurntable board;
  board.vanish_at_command = 2;  // INFO, SESSION, then HOME
  LogCapture log;
  capture::Turntable turntable(fakes::fake_link(board), fast());
  turntable.connect();
  turntable.home();
  EXPECT_EQ(turntable.firmware_resets(), 1) << log.text();
  EXPECT_NEAR(turntable.move_to(30), 30, 1e-9);
  EXPECT_NEAR(board.true_angle(), 30, 1e-9);
  EXPECT_EQ(log.text().find(kNotHomedWarning), std::string::npos) << log.text();
}

// The reset's `@boot` is lost on the line: the board's reply to the repeated MOVE carries
// session 0, not the one the host gave it, and that is enough to home again.
TEST(Turntable, ResetWhoseBootLineIsLostIsNoticedBySession) {
  fakes::FakeTurntable board;
  board.reset_at_command = 4;
  board.quiet_reset = true;
  capture::Turntable turntable(fakes::fake_link(board), fast());
  turntable.connect();
  turntable.move_to(10);
  turntable.move_to(20);
  EXPECT_NEAR(turntable.move_to(30), 30, 1e-9);
  EXPECT_NEAR(board.true_angle(), 30, 1e-9) << "the platter's position after an unseen reset";
  EXPECT_EQ(turntable.firmware_resets(), 1);
  EXPECT_NEAR(turntable.move_to(40), 40, 1e-9);
  EXPECT_EQ(turntable.firmware_resets(), 1) << "the new session is the board's now";
}

// A feed hold nobody asked for (a damaged byte that became `!`): the STATUS poll finds the move
// paused and `~` resumes it; the MOVE is not sent again.
TEST(Turntable, UnaskedFeedHoldIsResumed) {
  fakes::FakeTurntable board;
  board.hold_at_command = 2;  // INFO, SESSION, then this MOVE is held
  LogCapture log;
  capture::Turntable turntable(fakes::fake_link(board), fast());
  turntable.connect();
  EXPECT_NEAR(turntable.move_to(90), 90, 1e-9);
  EXPECT_NEAR(board.true_angle(), 90, 1e-9);
  EXPECT_EQ(board.resumes_seen(), 1);
  EXPECT_EQ(board.moves_executed(), 1) << "resumed, not moved again";
  EXPECT_NE(log.text().find("feed hold nobody asked for"), std::string::npos) << log.text();
}

// `busy` (the motion queue full, as when a move the host counted done is still running): the
// host waits for the board to be idle and sends the MOVE again, once.
TEST(Turntable, BusyBoardIsWaitedForAndTheMoveSentAgain) {
  fakes::FakeTurntable board;
  board.busy_at_command = 3;  // INFO, SESSION, the first MOVE, then this one
  LogCapture log;
  capture::Turntable turntable(fakes::fake_link(board), fast());
  turntable.connect();
  turntable.move_to(10);
  EXPECT_NEAR(turntable.move_to(20), 20, 1e-9);
  EXPECT_NEAR(board.true_angle(), 20, 1e-9);
  EXPECT_EQ(board.moves_executed(), 2) << "the refused MOVE is not counted as made";
  EXPECT_NE(log.text().find("motion queue is full"), std::string::npos) << log.text();
}

TEST(Turntable, VanishedPortIsReopenedAndTheMoveRepeated) {
  fakes::FakeTurntable board;
  board.vanish_at_command = 3;  // the second MOVE
  capture::Turntable turntable(fakes::fake_link(board), fast());
  turntable.connect();
  turntable.move_to(10);
  EXPECT_NEAR(turntable.move_to(20), 20, 1e-9);
  EXPECT_NEAR(board.true_angle(), 20, 1e-9);
  EXPECT_EQ(turntable.reconnects(), 1);
  EXPECT_EQ(turntable.firmware_resets(), 1) << "reopening a UNO's port resets it: home again";
}

// Unplugged while connecting (the INFO after the banner): waited for, then connected; no homing,
// since nothing had moved yet.
TEST(Turntable, PortThatVanishesWhileConnectingIsWaitedFor) {
  fakes::FakeTurntable board;
  board.vanish_at_command = 0;  // INFO
  capture::Turntable turntable(fakes::fake_link(board), fast());
  EXPECT_NE(turntable.connect().find("proto=1"), std::string::npos);
  EXPECT_EQ(turntable.firmware_resets(), 0);
  EXPECT_NEAR(turntable.move_to(10), 10, 1e-9);
}

TEST(Turntable, PortThatNeverComesBackIsAClearError) {
  fakes::FakeTurntable board;
  board.vanish_at_command = 2;  // the first MOVE, after INFO and SESSION
  board.vanished_opens = 1000000;
  capture::TurntableOptions options = fast();
  options.reconnect_timeout_ms = 200;
  capture::Turntable turntable(fakes::fake_link(board), options);
  turntable.connect();
  try {
    turntable.move_to(10);
    FAIL() << "a port that stays away must fail the move";
  } catch (const serial::SerialError& e) {
    EXPECT_NE(std::string(e.what()).find("did not come back"), std::string::npos) << e.what();
  }
}

TEST(Turntable, NoisyLineStillReachesEveryAngle) {
  fakes::FakeTurntable board;
  board.byte_fault_rate = 0.01;
  capture::Turntable turntable(fakes::fake_link(board), fast());
  turntable.connect();
  for (int i = 1; i <= 40; ++i) {
    const double target = i * 9.0;
    EXPECT_NEAR(turntable.move_to(target), target, 1e-9);
    EXPECT_NEAR(board.true_angle(), target, 1e-9);
  }
  EXPECT_GT(turntable.retransmissions(), 0) << "1% damaged bytes must have cost some retries";
}

TEST(Turntable, ResetWithoutAHomeSwitchStopsWithAClearError) {
  fakes::FakeTurntable board;
  board.has_home_switch = false;
  board.reset_at_command = 3;  // the second MOVE
  capture::Turntable turntable(fakes::fake_link(board), fast());
  turntable.connect();
  turntable.move_to(10);
  try {
    turntable.move_to(20);
    FAIL() << "a lost position that cannot be found again must stop the scan";
  } catch (const board::ProtocolError& e) {
    EXPECT_NE(std::string(e.what()).find("homing failed"), std::string::npos) << e.what();
  }
}

TEST(Turntable, StopRequestInterruptsAWait) {
  fakes::FakeTurntable board;
  board.speed_deg_s = 10;  // a long move
  capture::TurntableOptions options = fast();
  int polls = 0;
  options.stop_requested = [&] { return ++polls > 5; };
  capture::Turntable turntable(fakes::fake_link(board), options);
  turntable.connect();
  EXPECT_THROW(turntable.move_to(90), capture::Interrupted);
  turntable.stop();
  const double stopped = board.true_angle();
  EXPECT_LT(stopped, 90);
  EXPECT_NEAR(board.true_angle(), stopped, 1e-9) << "STOP halts the platter";
}

}  // namespace
