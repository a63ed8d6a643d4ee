#include "app/scan_command.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "app/board_command.h"
#include "fake_turntable.h"
#include "scanfolder/scan_writer.h"
#include "test_files.h"

namespace {
namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  return scan_test::fresh_dir("scan_command", name);
}

using scan_test::read_text;

struct Outcome {
  int status;
  std::string out, err;
};

Outcome scan(const app::ScanRequest& request, fakes::FakeTurntable& board,
             fakes::CameraFaults faults = {}, std::function<bool()> stop = nullptr) {
  app::ScanParts parts;
  parts.link = fakes::fake_link(board);
  parts.camera = std::make_unique<fakes::FakeCamera>(board, faults);
  parts.boot_timeout_ms = 50;
  parts.stop_requested = std::move(stop);
  std::ostringstream out, err;
  const int status = app::run_scan(request, std::move(parts), out, err);
  return {status, out.str(), err.str()};
}

app::ScanRequest request(const fs::path& out, int images) {
  app::ScanRequest r;
  r.out = out.string();
  r.images = images;
  r.no_reconstruct = true;
  return r;
}

TEST(ScanCommand, ScansIntoTheFolderWithALogAndASummary) {
  const fs::path dir = fresh_dir("plain");
  fakes::FakeTurntable board;
  const Outcome run = scan(request(dir, 8), board);
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("scan complete: 8/8 shots"), std::string::npos) << run.out;
  EXPECT_NE(read_text(dir / "scan.log").find("shot 7 at 315.000°"), std::string::npos);
  EXPECT_NE(read_text(dir / "scan.json").find("\"board\": \"fw=fake-1.0 proto=1\""),
            std::string::npos);
  EXPECT_TRUE(fs::is_regular_file(dir / "images/0007.jpg"));
}

// A homed scan resumed on a board that restarted (a new board: an UNO resets when its port is
// opened) homes again before the next shot.
TEST(ScanCommand, InterruptedScanSaysHowToResumeAndResumeFinishesIt) {
  const fs::path dir = fresh_dir("resume");
  fakes::FakeTurntable board;
  app::ScanRequest homed = request(dir, 8);
  homed.home = true;
  const Outcome first = scan(homed, board, {}, [&] { return fs::exists(dir / "images/0003.jpg"); });
  ASSERT_EQ(first.status, 130) << first.err;
  EXPECT_NE(first.out.find("scan interrupted: 4/8"), std::string::npos) << first.out;
  EXPECT_NE(first.out.find("scanhost scan --resume " + dir.string()), std::string::npos)
      << first.out;

  app::ScanRequest resume;
  resume.resume = dir.string();
  resume.no_reconstruct = true;
  resume.images = 5;
  fakes::FakeTurntable other;
  const Outcome conflicting = scan(resume, other);
  EXPECT_EQ(conflicting.status, 2) << "a resumed scan keeps its own N";
  EXPECT_NE(conflicting.err.find("differs from the 8"), std::string::npos) << conflicting.err;
  resume.images.reset();
  fakes::FakeTurntable board2;
  const Outcome second = scan(resume, board2);
  ASSERT_EQ(second.status, 0) << second.err;
  EXPECT_NE(second.out.find("scan complete: 8/8"), std::string::npos) << second.out;
  EXPECT_NE(second.out.find("homing again"), std::string::npos) << second.out;

  const std::string journal = read_text(dir / "journal.jsonl");
  fakes::FakeTurntable board3;
  const Outcome third = scan(resume, board3);
  EXPECT_EQ(third.status, 0);
  EXPECT_NE(third.out.find("nothing to do"), std::string::npos);
  EXPECT_EQ(read_text(dir / "journal.jsonl"), journal);
  EXPECT_EQ(board3.commands_seen(), 0) << "a complete folder is not even connected to";
}

// Without --home the scan's angles are wherever the platter stood when it began: a board that
// restarted since cannot find them again, and the resume is refused with the folder unchanged.
TEST(ScanCommand, ResumeOnARestartedBoardOfAnUnhomedScanIsRefused) {
  const fs::path dir = fresh_dir("resume-unhomed");
  fakes::FakeTurntable board;
  ASSERT_EQ(
      scan(request(dir, 8), board, {}, [&] { return fs::exists(dir / "images/0002.jpg"); }).status,
      130);
  const std::string journal = read_text(dir / "journal.jsonl");
  app::ScanRequest resume;
  resume.resume = dir.string();
  resume.no_reconstruct = true;
  fakes::FakeTurntable restarted;
  const Outcome refused = scan(resume, restarted);
  EXPECT_EQ(refused.status, 1);
  EXPECT_NE(refused.err.find("did not start at the home switch"), std::string::npos) << refused.err;
  EXPECT_EQ(read_text(dir / "journal.jsonl"), journal);
  EXPECT_EQ(restarted.moves_executed(), 0);

  // The same board, never restarted (an UNO with its auto-reset cut): it answers the session of
  // the last shot, so its angles are still the scan's and the scan goes on without homing.
  const Outcome continued = scan(resume, board);
  ASSERT_EQ(continued.status, 0) << continued.err;
  EXPECT_NE(continued.out.find("scan complete: 8/8"), std::string::npos) << continued.out;
  EXPECT_EQ(continued.out.find("homing again"), std::string::npos) << continued.out;
}

TEST(ScanCommand, CameraThatNeverAnswersExitsNonZeroKeepingTheFolder) {
  const fs::path dir = fresh_dir("silent");
  fakes::FakeTurntable board;
  fakes::CameraFaults faults;
  faults.never_answers = true;
  const Outcome run = scan(request(dir, 4), board, faults);
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("no usable image"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("--resume"), std::string::npos) << run.err;
}

TEST(ScanCommand, BadConfigurationExitsTwoBeforeTouchingTheBoard) {
  fakes::FakeTurntable board;
  app::ScanRequest r = request(fresh_dir("bad"), 0);
  const Outcome run = scan(r, board);
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("images must be in 1..3600"), std::string::npos) << run.err;
  EXPECT_EQ(board.commands_seen(), 0);
}

TEST(ScanCommand, ExistingOutputFolderIsNeverOverwritten) {
  const fs::path dir = fresh_dir("twice");
  fakes::FakeTurntable board;
  ASSERT_EQ(scan(request(dir, 2), board).status, 0);
  fakes::FakeTurntable board2;
  const Outcome again = scan(request(dir, 2), board2);
  EXPECT_EQ(again.status, 1);
  EXPECT_NE(again.err.find("already exists"), std::string::npos) << again.err;
}

// A latched alarm cannot be resumed past: the scan says which alarm, its cause and the two
// commands, in order; `board clear` is refused while the button is held, then clears it.
TEST(ScanCommand, AnAlarmSaysItsCauseAndTheCommandThatClearsIt) {
  const fs::path dir = fresh_dir("alarm");
  fakes::FakeTurntable board;
  board.estop_at_move = 4;  // HOME, then shots 0..2 taken
  board.estop_held = true;
  app::ScanRequest homed = request(dir, 6);
  homed.home = true;
  const Outcome stopped = scan(homed, board);
  EXPECT_EQ(stopped.status, 1);
  EXPECT_NE(stopped.err.find("latched alarm estop: the e-stop button was pressed"),
            std::string::npos)
      << stopped.err;
  const size_t clear = stopped.err.find("1. scanhost board clear");
  const size_t resume = stopped.err.find("2. scanhost scan --resume " + dir.string());
  EXPECT_NE(clear, std::string::npos) << stopped.err;
  EXPECT_GT(resume, clear) << stopped.err;
  EXPECT_EQ(scanfolder::ScanFolder::open_for_resume(dir).next_index(), 3);

  app::BoardRequest r;
  r.boot_timeout_ms = 50;
  r.action = {"clear"};
  std::ostringstream out, err;
  EXPECT_EQ(app::run_board(r, fakes::fake_link(board), out, err), 1);
  EXPECT_NE(err.str().find("alarm estop cannot be cleared yet"), std::string::npos) << err.str();
  r.action = {"move", "10"};
  std::ostringstream move_out, move_err;
  EXPECT_EQ(app::run_board(r, fakes::fake_link(board), move_out, move_err), 1);
  EXPECT_NE(move_err.str().find("until `scanhost board clear`"), std::string::npos)
      << move_err.str();
  board.estop_held = false;
  r.action = {"clear"};
  std::ostringstream cleared, no_err;
  EXPECT_EQ(app::run_board(r, fakes::fake_link(board), cleared, no_err), 0) << no_err.str();
  EXPECT_NE(cleared.str().find("alarm estop cleared"), std::string::npos) << cleared.str();

  app::ScanRequest again;
  again.resume = dir.string();
  again.no_reconstruct = true;
  const Outcome resumed = scan(again, board);
  EXPECT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("homing again"), std::string::npos) << "steps may have been lost";
  EXPECT_NE(resumed.out.find("scan complete: 6/6"), std::string::npos) << resumed.out;

  // Without --home there is no way back to the scan's angles: a new scan is what to do.
  const fs::path unhomed_dir = fresh_dir("alarm_unhomed");
  fakes::FakeTurntable unhomed;
  unhomed.estop_at_move = 1;
  const Outcome lost = scan(request(unhomed_dir, 6), unhomed);
  EXPECT_EQ(lost.status, 1);
  EXPECT_NE(lost.err.find("2. a new scan, with --home"), std::string::npos) << lost.err;
}

TEST(BoardCommand, MovesAndReportsTheAngle) {
  fakes::FakeTurntable board;
  app::BoardRequest r;
  r.boot_timeout_ms = 50;
  r.action = {"move", "90"};
  std::ostringstream out, err;
  EXPECT_EQ(app::run_board(r, fakes::fake_link(board), out, err), 0) << err.str();
  EXPECT_EQ(out.str(), "deg=90.000\n");
  EXPECT_NEAR(board.true_angle(), 90, 1e-9);
}

TEST(BoardCommand, ConfigGetAndSetAndBadActions) {
  fakes::FakeTurntable board;
  app::BoardRequest r;
  r.boot_timeout_ms = 50;
  r.action = {"config", "set", "settle_ms", "2"};
  std::ostringstream out, err;
  EXPECT_EQ(app::run_board(r, fakes::fake_link(board), out, err), 0) << err.str();
  EXPECT_EQ(out.str(), "settle_ms=2\n");
  for (const std::vector<std::string>& bad :
       {std::vector<std::string>{}, {"move"}, {"move", "north"}, {"config", "set", "x"}, {"fly"}}) {
    r.action = bad;
    std::ostringstream o, e;
    EXPECT_EQ(app::run_board(r, fakes::fake_link(board), o, e), 2);
    EXPECT_NE(e.str().find("usage: scanhost board"), std::string::npos);
  }
}

}  // namespace
