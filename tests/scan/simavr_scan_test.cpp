// The 80-image scan against the real firmware image (turntable.elf) in the simavr harness,
// reached through a pseudo-terminal exactly as a UNO on /dev/ttyACM0 would be. The camera reads
// the platter's true angle from the coil patterns the firmware drives (IN1..IN4).
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <mutex>
#include <thread>

#include "capture/scan_loop.h"
#include "fake_turntable.h"
#include "simavr/pty_bridge.h"
#include "simavr/signals.h"
#include "simavr/simulated_board.h"

namespace {
namespace fs = std::filesystem;

constexpr double kDegPerHalfStep = 360.0 / 2400;  // default profile: 200 steps, half, 6:1

// The simulated board and its pty on their own thread, counting the motor's half-steps.
class FirmwareOnPty {
 public:
  FirmwareOnPty(const std::string& elf, const std::string& link)
      : board_(elf), bridge_(board_, link) {
    board_.on_coils([this](uint64_t cycle, uint8_t coils) {
      std::lock_guard<std::mutex> lock(mutex_);
      steps_.on_coils(cycle, coils);
    });
    thread_ = std::thread([this] {
      while (!stop_) {
        bridge_.pump();
        if (!board_.run_for(avrsim::kCpuHz / 2000)) break;
      }
    });
  }
  ~FirmwareOnPty() {
    stop_ = true;
    thread_.join();
  }
  double platter_deg() {
    std::lock_guard<std::mutex> lock(mutex_);
    return static_cast<double>(steps_.position_half_steps()) * kDegPerHalfStep;
  }

 private:
  avrsim::SimulatedBoard board_;
  avrsim::PtyBridge bridge_;
  std::mutex mutex_;
  avrsim::StepCounter steps_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

class CoilCamera : public camera::Camera {
 public:
  explicit CoilCamera(FirmwareOnPty& firmware) : firmware_(firmware) {}
  std::string describe() const override { return "coil camera"; }
  camera::Frame capture() override {
    camera::Frame frame;
    const double angle = firmware_.platter_deg();
    frame.encoded = fakes::platter_image(angle);
    true_angles[scanfolder::sha256_hex(frame.encoded.data(), frame.encoded.size())] = angle;
    return frame;
  }
  std::map<std::string, double> true_angles;

 private:
  FirmwareOnPty& firmware_;
};

TEST(SimavrScan, EightyShotsOnTheRealFirmwareEachAtItsAngle) {
  const std::string elf = SCANNER_FIRMWARE_ELF;
  if (!std::ifstream(elf).good()) GTEST_SKIP() << "turntable.elf not built yet: " << elf;
  char dir_template[] = "/tmp/scan-simavr-XXXXXX";
  ASSERT_NE(mkdtemp(dir_template), nullptr);
  const std::string link = std::string(dir_template) + "/turntable";
  {
    FirmwareOnPty firmware(elf, link);
    CoilCamera camera(firmware);
    capture::TurntableOptions options;
    options.boot_timeout_ms = 2000;
    capture::Turntable turntable(capture::make_serial_link(link, 115200), options);
    EXPECT_NE(turntable.connect().find("proto=1"), std::string::npos);
    scanfolder::ScanManifest manifest;
    manifest.images = 80;
    scanfolder::ScanFolder folder =
        scanfolder::ScanFolder::create(std::string(dir_template) + "/scan", manifest);
    const capture::ScanSummary summary = capture::run_capture(folder, turntable, camera, {});
    ASSERT_TRUE(summary.complete);
    ASSERT_EQ(folder.shots().size(), 80u);
    for (const scanfolder::ShotRecord& shot : folder.shots()) {
      ASSERT_TRUE(shot.reported_deg);
      EXPECT_NEAR(*shot.reported_deg, shot.commanded_deg, 0.05) << shot.file;
      EXPECT_NEAR(camera.true_angles.at(shot.sha256), shot.commanded_deg, 0.05) << shot.file;
    }
    EXPECT_EQ(camera.true_angles.size(), 80u) << "80 distinct images";
  }
  fs::remove_all(dir_template);
}

}  // namespace
