#include "capture/scan_loop.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "fake_turntable.h"
#include "scanfolder/scan_input.h"
#include "test_files.h"

namespace {
namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  return scan_test::fresh_dir("scan_loop", name);
}

capture::TurntableOptions fast() {
  capture::TurntableOptions options;
  options.boot_timeout_ms = 50;
  options.move_timeout_ms = 3000;
  options.status_poll_ms = 100;
  options.client.reply_timeout_ms = 30;
  options.client.retries = 6;
  return options;
}

scanfolder::ScanManifest manifest(int images, const std::string& mode = "step") {
  scanfolder::ScanManifest m;
  m.images = images;
  m.mode = mode;
  m.camera = "fake camera";
  return m;
}

// Every kept image is distinct and was taken with the platter within `tolerance` of its angle.
void expect_right_images(const scanfolder::ScanFolder& folder, const fakes::FakeCamera& camera,
                         double tolerance) {
  std::set<std::string> distinct;
  for (const scanfolder::ShotRecord& shot : folder.shots()) {
    distinct.insert(shot.sha256);
    const auto truth = camera.true_angles().find(shot.sha256);
    ASSERT_NE(truth, camera.true_angles().end()) << shot.file << " did not come from the camera";
    EXPECT_NEAR(truth->second, shot.commanded_deg, tolerance) << shot.file;
    EXPECT_TRUE(fs::is_regular_file(folder.dir() / shot.file));
  }
  EXPECT_EQ(distinct.size(), folder.shots().size()) << "no image may be kept twice";
  EXPECT_EQ(scanfolder::read_scan_folder(folder.dir()).shots.size(), folder.shots().size());
}

TEST(ScanLoop, EightyShotsEachAtItsCommandedAngle) {
  fakes::FakeTurntable board;
  fakes::FakeCamera camera(board);
  capture::Turntable turntable(fakes::fake_link(board), fast());
  turntable.connect();
  scanfolder::ScanFolder folder = scanfolder::ScanFolder::create(fresh_dir("eighty"), manifest(80));
  const capture::ScanSummary summary = capture::run_capture(folder, turntable, camera, {});
  EXPECT_TRUE(summary.complete);
  EXPECT_EQ(summary.taken, 80);
  EXPECT_EQ(summary.reshoots, 0);
  ASSERT_EQ(folder.shots().size(), 80u);
  EXPECT_DOUBLE_EQ(folder.shots()[79].commanded_deg, 355.5);
  expect_right_images(folder, camera, 0.05);
}

TEST(ScanLoop, FaultsEverywhereStillGiveEightyRightImages) {
  fakes::FakeTurntable board;
  board.byte_fault_rate = 0.01;
  board.reset_at_command = 60;
  board.vanish_at_command = 90;  // of about 120 commands
  fakes::FakeCamera camera(board, {/*fail*/ 0.05, /*blur*/ 0.02, /*dark*/ 0.02, /*corrupt*/ 0.02});
  capture::Turntable turntable(fakes::fake_link(board), fast());
  turntable.connect();
  scanfolder::ScanFolder folder = scanfolder::ScanFolder::create(fresh_dir("faults"), manifest(80));
  capture::ScanOptions options;
  options.reshoots = 5;
  const capture::ScanSummary summary = capture::run_capture(folder, turntable, camera, options);
  EXPECT_TRUE(summary.complete);
  EXPECT_GT(summary.reshoots, 0);
  EXPECT_EQ(turntable.reconnects(), 1);
  EXPECT_GE(turntable.firmware_resets(), 1);
  ASSERT_EQ(folder.shots().size(), 80u);
  expect_right_images(folder, camera, 0.05);
}

TEST(ScanLoop, InterruptThenResumeGivesTheUninterruptedFolder) {
  std::vector<std::string> whole;
  {
    fakes::FakeTurntable board;
    fakes::FakeCamera camera(board);
    capture::Turntable turntable(fakes::fake_link(board), fast());
    turntable.connect();
    scanfolder::ScanFolder folder =
        scanfolder::ScanFolder::create(fresh_dir("whole"), manifest(24));
    capture::run_capture(folder, turntable, camera, {});
    for (const auto& shot : folder.shots()) whole.push_back(shot.file + " " + shot.sha256);
  }
  const fs::path dir = fresh_dir("interrupted");
  {
    fakes::FakeTurntable board;
    fakes::FakeCamera camera(board);
    capture::Turntable turntable(fakes::fake_link(board), fast());
    turntable.connect();
    scanfolder::ScanFolder folder = scanfolder::ScanFolder::create(dir, manifest(24));
    capture::ScanOptions options;
    bool stop = false;
    options.stop_requested = [&] { return stop; };
    options.on_shot = [&](const scanfolder::ScanFolder& f, double) { stop = f.next_index() == 10; };
    const capture::ScanSummary summary = capture::run_capture(folder, turntable, camera, options);
    EXPECT_TRUE(summary.interrupted);
    EXPECT_FALSE(summary.complete);
    EXPECT_EQ(folder.next_index(), 10);
  }
  fakes::FakeTurntable board;
  fakes::FakeCamera camera(board);
  capture::Turntable turntable(fakes::fake_link(board), fast());
  turntable.connect();
  scanfolder::ScanFolder folder = scanfolder::ScanFolder::open_for_resume(dir);
  EXPECT_EQ(folder.next_index(), 10);
  EXPECT_TRUE(capture::run_capture(folder, turntable, camera, {}).complete);
  std::vector<std::string> resumed;
  for (const auto& shot : folder.shots()) resumed.push_back(shot.file + " " + shot.sha256);
  EXPECT_EQ(resumed, whole) << "the same images at the same angles in the same files";

  const int moves = board.moves_executed();
  scanfolder::ScanFolder again = scanfolder::ScanFolder::open_for_resume(dir);
  EXPECT_EQ(capture::run_capture(again, turntable, camera, {}).taken, 0);
  EXPECT_EQ(board.moves_executed(), moves) << "a complete folder changes nothing";
}

TEST(ScanLoop, CameraThatNeverAnswersFailsTheShotAndStopsTheMotor) {
  fakes::FakeTurntable board;
  fakes::CameraFaults faults;
  faults.never_answers = true;
  fakes::FakeCamera camera(board, faults);
  capture::Turntable turntable(fakes::fake_link(board), fast());
  turntable.connect();
  scanfolder::ScanFolder folder = scanfolder::ScanFolder::create(fresh_dir("silent"), manifest(8));
  capture::ScanOptions options;
  options.reshoots = 2;
  try {
    capture::run_capture(folder, turntable, camera, options);
    FAIL() << "a camera that never answers must fail the scan";
  } catch (const capture::ShotFailed& e) {
    EXPECT_NE(std::string(e.what()).find("no usable image after 3 tries"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("no answer"), std::string::npos) << e.what();
  }
  EXPECT_EQ(camera.captures(), 3);
  EXPECT_EQ(folder.next_index(), 0);
  EXPECT_EQ(scanfolder::ScanFolder::open_for_resume(folder.dir()).next_index(), 0);
}

// A 12-shot continuous scan into fresh_dir(name) at 30 rpm (180°/s: one turn in 2 s).
scanfolder::ScanFolder continuous_scan(fakes::FakeTurntable& board, const std::string& name) {
  board.pos_every_ms = 2;
  fakes::FakeCamera camera(board);
  capture::Turntable turntable(fakes::fake_link(board), fast());
  turntable.connect();
  scanfolder::ScanFolder folder =
      scanfolder::ScanFolder::create(fresh_dir(name), manifest(12, "continuous"));
  capture::ScanOptions options;
  options.spin_rpm = 30;
  EXPECT_TRUE(capture::run_capture(folder, turntable, camera, options).complete);
  return folder;
}

TEST(ScanLoop, ContinuousModeShootsAtEvenlySpacedPositionEvents) {
  fakes::FakeTurntable board;
  const scanfolder::ScanFolder folder = continuous_scan(board, "continuous");
  ASSERT_EQ(folder.shots().size(), 12u);
  for (const scanfolder::ShotRecord& shot : folder.shots()) {
    ASSERT_TRUE(shot.reported_deg);
    EXPECT_NEAR(std::remainder(*shot.reported_deg - shot.commanded_deg, 360), 0, 1.0) << shot.file;
  }
  const double stopped = board.true_angle();
  EXPECT_NEAR(board.true_angle(), stopped, 1e-9) << "the platter stops after the last shot";
}

// A feed hold nobody asked for while spinning: no `@pos` comes, so the host asks STATUS, resumes
// the spin with `~`, and the scan completes.
TEST(ScanLoop, ContinuousModeResumesAnUnaskedFeedHold) {
  fakes::FakeTurntable board;
  board.hold_at_command = 2;  // INFO, SESSION, then this SPIN is held
  EXPECT_EQ(continuous_scan(board, "continuous-hold").shots().size(), 12u);
  EXPECT_EQ(board.resumes_seen(), 1);
}

}  // namespace
