// `scanhost scan --sim`: the built-in simulator reached through the real serial (termios pty) and
// network camera code. Each shot's true platter angle (the simulator's ground truth) must match
// its commanded angle; the scan's zero is where the platter stood at the first shot, since the
// gear's backlash is taken up before it.
#include <gtest/gtest.h>

#include <regex>
#include <sstream>

#include "app/scan_command.h"
#include "sim_scan_checks.h"

namespace {
namespace fs = std::filesystem;

app::ScanRequest small_sim_scan(const std::string& name, int images) {
  const fs::path dir = fs::path(testing::TempDir()) / name;
  fs::remove_all(dir);
  app::ScanRequest r;
  r.out = dir.string();
  r.images = images;
  r.sim = true;
  r.sim_flags.objects = {"vase"};
  r.sim_flags.options.camera.settings.width = 160;
  r.sim_flags.options.camera.settings.height = 120;
  r.no_reconstruct = true;
  return r;
}

// The number after `key=` in the simulator's summary line.
long counted(const std::string& out, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(out, m, std::regex(" " + key + "=([0-9]+)"))) return -1;
  return std::stol(m[1]);
}

TEST(SimScan, EveryShotAtItsCommandedAngleWithGroundTruth) {
  app::ScanRequest r = small_sim_scan("scan_sim_shots", 6);
  r.sim_flags.options.speedup = 4;
  r.sim_flags.options.camera.settings.width = 320;
  r.sim_flags.options.camera.settings.height = 240;
  std::ostringstream out, err;
  ASSERT_EQ(app::run_scan(r, {}, out, err), 0) << err.str();
  EXPECT_NE(out.str().find("scan complete: 6/6 shots"), std::string::npos) << out.str();
  simscan::expect_complete_scan(r.out, 6, 0.05);
  for (int i = 0; i < 6; ++i) {
    char mask[40];
    std::snprintf(mask, sizeof mask, "groundtruth/masks/%04d.png", i);
    EXPECT_TRUE(fs::is_regular_file(fs::path(r.out) / mask)) << mask;
  }
  EXPECT_GT(fs::file_size(fs::path(r.out) / "groundtruth/object.ply"), 1000u);
}

// The fault test: 1 % of the serial bytes damaged (half dropped, half with a bit flipped,
// both ways), one unplug, one firmware reset in the middle of a move and 5 % camera failures
// (refused connections, damaged JPEGs, captures never answered). Still 80 distinct images, each
// at its angle, nothing lost and nothing twice. --home: after the reset the scan re-homes, and
// only a scan that started at the switch keeps its angles through that.
TEST(SimScan, EightyShotsRideOutDamagedBytesUnplugResetAndCameraFailures) {
  app::ScanRequest r = small_sim_scan("scan_sim_faults", 80);
  r.home = true;
  r.camera_timeout_ms = 1500;
  sim::SimOptions& o = r.sim_flags.options;
  o.speedup = 25;
  o.seed = 7;
  o.serial.drop = 0.005;
  o.serial.corrupt = 0.005;
  o.unplug_at_s = {45};  // simulated seconds: connecting takes at most 12.5 (below), homing 12
  o.unplug_for_s = 2;
  o.reset_after_steps = 3600;  // net motor steps: homing takes about 2400, then 30 a shot
  o.camera.server.faults.refuse_rate = 0.02;
  o.camera.server.faults.corrupt_rate = 0.02;
  o.camera.server.faults.timeout_rate = 0.01;
  app::ScanParts parts;
  parts.boot_timeout_ms = 500;  // wall time: a damaged `@boot` is given up on quickly
  std::ostringstream out, err;
  ASSERT_EQ(app::run_scan(r, std::move(parts), out, err), 0) << err.str() << out.str();
  const std::string summary = out.str();
  EXPECT_NE(summary.find("scan complete: 80/80 shots"), std::string::npos) << summary;
  simscan::expect_complete_scan(r.out, 80, 0.05);

  // Every fault happened, and the host saw the board ones.
  EXPECT_GT(counted(summary, "dropped"), 0) << summary;
  EXPECT_GT(counted(summary, "corrupted"), 0) << summary;
  EXPECT_EQ(counted(summary, "unplugs"), 1) << summary;
  EXPECT_GE(counted(summary, "resets"), 1) << summary;
  EXPECT_GT(counted(summary, "camera_refused") + counted(summary, "camera_corrupted") +
                counted(summary, "camera_timeouts"),
            0)
      << summary;
  EXPECT_TRUE(std::regex_search(summary, std::regex("[1-9][0-9]* reconnects"))) << summary;
  EXPECT_TRUE(std::regex_search(summary, std::regex("[1-9][0-9]* firmware resets"))) << summary;
  EXPECT_TRUE(std::regex_search(summary, std::regex("[1-9][0-9]* re-shoots"))) << summary;
}

}  // namespace

namespace {

// The same 80-image scan with the real turntable.elf in simavr behind the simulator's pty
// (`--sim-firmware`): the firmware binary that is flashed, not the host-built core.
TEST(SimScan, EightyShotsOnTheRealFirmwareBinary) {
#ifndef SCANNER_FIRMWARE_ELF
  GTEST_SKIP() << "needs libsimavr and the AVR cross build (turntable.elf)";
#else
  app::ScanRequest r = small_sim_scan("scan_sim_elf", 80);
  r.sim_flags.options.firmware_elf = SCANNER_FIRMWARE_ELF;
  r.sim_flags.options.speedup = 8;
  std::ostringstream out, err;
  ASSERT_EQ(app::run_scan(r, {}, out, err), 0) << err.str() << out.str();
  EXPECT_NE(out.str().find("scan complete: 80/80 shots"), std::string::npos) << out.str();
  simscan::expect_complete_scan(r.out, 80, 0.05);
#endif
}

}  // namespace
