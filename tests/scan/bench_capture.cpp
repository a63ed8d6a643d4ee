// bench-capture: one scan against the fake board and camera with the default machine profile's
// motion (trapezoidal moves, firmware settle) and a 1920x1080 camera, timed on the host.
// Prints name=value lines: the per-shot cycle against the sum of its parts (move + settle +
// exposure + transfer, as the fakes spent them), the host's overhead ratio and the whole capture.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>
#include <thread>

#include <unistd.h>

#include "capture/scan_loop.h"
#include "fake_turntable.h"
#include "profile/machine_profile.h"
#include "spdlog/spdlog.h"

namespace {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// A 1920x1080 camera: exposes for `exposure_ms`, then renders and encodes the view (its transfer).
class BenchCamera : public camera::Camera {
 public:
  BenchCamera(fakes::FakeTurntable& board, int exposure_ms) : board_(board), exposure_ms_(exposure_ms) {
    texture_ = cv::Mat(1080, 1920, CV_8UC3);
    cv::randu(texture_, 40, 220);
    cv::GaussianBlur(texture_, texture_, cv::Size(0, 0), 1.5);
  }
  std::string describe() const override { return "bench camera 1920x1080"; }
  camera::Frame capture() override {
    const auto start = Clock::now();
    const double angle = board_.true_angle();
    std::this_thread::sleep_for(std::chrono::milliseconds(exposure_ms_));
    const cv::Mat turn = cv::getRotationMatrix2D(cv::Point2f(960, 540), angle, 1.0);
    cv::Mat view;
    cv::warpAffine(texture_, view, turn, texture_.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
    camera::Frame frame;
    cv::imencode(".jpg", view, frame.encoded, {cv::IMWRITE_JPEG_QUALITY, 90});
    seconds += std::chrono::duration<double>(Clock::now() - start).count();
    return frame;
  }
  double seconds = 0;  // spent inside capture(): exposure and transfer

 private:
  fakes::FakeTurntable& board_;
  int exposure_ms_;
  cv::Mat texture_;
};

}  // namespace

int main(int argc, char** argv) {
  const std::string profile_path = argc > 1 ? argv[1] : MACHINE_PROFILE_PATH;
  const int images = argc > 2 ? std::atoi(argv[2]) : 80;
  const profile::MachineProfile p = profile::load_profile(profile_path);
  spdlog::set_level(spdlog::level::warn);  // only the figures on stdout
  const double deg_per_step = 360.0 / p.steps_per_platter_rev();

  fakes::FakeTurntable board;
  board.speed_deg_s = p.max_speed * deg_per_step;
  board.accel_deg_s2 = p.acceleration * deg_per_step;
  board.settle_ms = static_cast<int>(p.settle_ms);
  BenchCamera camera(board, 30);
  capture::TurntableOptions options;
  options.boot_timeout_ms = 50;
  capture::Turntable turntable(fakes::fake_link(board), options);
  turntable.connect();

  const fs::path dir = fs::temp_directory_path() / ("bench-capture-" + std::to_string(::getpid()));
  capture::ScanManifest manifest;
  manifest.images = images;
  capture::ScanFolder folder = capture::ScanFolder::create(dir, manifest);
  const capture::ScanSummary s = capture::run_capture(folder, turntable, camera, {});
  fs::remove_all(dir);
  if (!s.complete) {
    std::fprintf(stderr, "bench-capture: the scan did not complete\n");
    return 1;
  }
  // The parts are what the fakes really spent: motion and settle, exposure and transfer.
  const double parts = board.motion_seconds() + camera.seconds;
  std::printf("images=%d\n", images);
  std::printf("profile_steps_per_rev=%u\nprofile_settle_ms=%u\n", p.steps_per_platter_rev(), p.settle_ms);
  std::printf("shot_cycle_ms=%.2f\n", 1000 * s.seconds / images);
  std::printf("shot_parts_ms=%.2f\n", 1000 * parts / images);
  std::printf("shot_move_settle_ms=%.2f\n", 1000 * board.motion_seconds() / images);
  std::printf("shot_exposure_transfer_ms=%.2f\n", 1000 * camera.seconds / images);
  std::printf("host_overhead_ms=%.2f\n", 1000 * (s.seconds - parts) / images);
  std::printf("host_overhead_ratio=%.4f\n", (s.seconds - parts) / parts);
  std::printf("host_overhead_target=0.05\n");
  std::printf("capture_s=%.2f\ncapture_parts_s=%.2f\n", s.seconds, parts);
  std::printf("capture_vs_parts_ratio=%.4f\n", s.seconds / parts);
  return 0;
}
