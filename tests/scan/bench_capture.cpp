// bench-capture: one scan against the fake board and camera with the default machine profile's
// motion (trapezoidal moves, firmware settle) and a 1920x1080 camera, timed on the host.
// Prints name=value lines: the per-shot cycle against the sum of its parts (move + settle +
// exposure + transfer, as the fakes spent them), the host's overhead ratio and the whole capture;
// then the host's own steps on the same images, each beside the unoptimised way (baseline): the
// shot check (full-size cv::imdecode) and the commit (image, folder and journal fsynced in turn).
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
#include "scanfolder/scan_writer.h"
#include "spdlog/spdlog.h"

namespace {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// A 1920x1080 camera: exposes for `exposure_ms`, then renders and encodes the view (its transfer).
class BenchCamera : public camera::Camera {
 public:
  BenchCamera(fakes::FakeTurntable& board, int exposure_ms)
      : board_(board), exposure_ms_(exposure_ms) {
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
    if (samples.size() < 8) samples.push_back(frame.encoded);
    return frame;
  }
  double seconds = 0;                         // spent inside capture(): exposure and transfer
  std::vector<std::vector<uint8_t>> samples;  // the first images, for the per-step figures

 private:
  fakes::FakeTurntable& board_;
  int exposure_ms_;
  cv::Mat texture_;
};

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The shot check before this work: a full-size decode through OpenCV, a 64-bit Laplacian
// and a pass per exposure figure.
double baseline_check(const std::vector<uint8_t>& encoded) {
  const cv::Mat grey = cv::imdecode(encoded, cv::IMREAD_GRAYSCALE);
  cv::Mat laplacian;
  cv::Laplacian(grey, laplacian, CV_64F);
  cv::Scalar mean, deviation;
  cv::meanStdDev(laplacian, mean, deviation);
  const double level = cv::mean(grey)[0];
  const int clipped = cv::countNonZero(grey <= 2) + cv::countNonZero(grey >= 253);
  return deviation[0] + level + clipped;
}

// The commit before this work: image, folder and journal fsynced one after the other.
void baseline_commit(const fs::path& dir, int index, const std::vector<uint8_t>& image) {
  const std::string name = scanfolder::ScanFolder::file_for(index, ".jpg");
  scanfolder::write_file_atomically(dir / name, std::string(image.begin(), image.end()));
  const std::string line = "{\"index\": " + std::to_string(index) + ", \"sha256\": \"" +
                           scanfolder::sha256_hex(image.data(), image.size()) + "\"}\n";
  std::FILE* journal = std::fopen((dir / "journal.jsonl").c_str(), "a");
  std::fputs(line.c_str(), journal);
  std::fflush(journal);
  ::fsync(::fileno(journal));
  std::fclose(journal);
}

// Per-image milliseconds of the shot check and the commit, each against its baseline, over the
// camera's sample images (the check alone, then the commit overlapped with it as scan_loop does).
void host_steps(const std::vector<std::vector<uint8_t>>& samples, const fs::path& dir) {
  const int rounds = 3;
  double check = 0, check_base = 0, commit = 0, commit_base = 0, overlapped = 0;
  double sink = 0;
  scanfolder::ScanManifest manifest;
  manifest.images = rounds * static_cast<int>(samples.size());
  scanfolder::ScanFolder folder = scanfolder::ScanFolder::create(dir / "new", manifest);
  fs::create_directories(dir / "base/images");
  int index = 0;
  for (int round = 0; round < rounds; ++round) {
    for (const std::vector<uint8_t>& image : samples) {
      auto start = Clock::now();
      sink += baseline_check(image);
      check_base += seconds_since(start);
      start = Clock::now();
      sink += capture::measure_shot(image).sharpness;
      check += seconds_since(start);
      start = Clock::now();
      baseline_commit(dir / "base", index++, image);
      commit_base += seconds_since(start);
      scanfolder::ShotRecord record;
      record.index = folder.next_index();
      start = Clock::now();
      scanfolder::StagedImage staged = folder.stage(image, ".jpg");
      const auto checked = Clock::now();
      sink += capture::measure_shot(image).sharpness;
      const double check_time = seconds_since(checked);
      folder.commit(record, std::move(staged));
      overlapped += seconds_since(start);
      commit += seconds_since(start) - check_time;
    }
  }
  const double n = index;
  std::printf("check_ms=%.2f\ncheck_baseline_ms=%.2f\ncheck_speedup=%.2f\n", 1000 * check / n,
              1000 * check_base / n, check_base / check);
  std::printf("commit_ms=%.2f\ncommit_baseline_ms=%.2f\ncommit_speedup=%.2f\n", 1000 * commit / n,
              1000 * commit_base / n, commit_base / commit);
  std::printf("check_and_commit_ms=%.2f\ncheck_and_commit_baseline_ms=%.2f\n",
              1000 * overlapped / n, 1000 * (check_base + commit_base) / n);
  std::printf("check_and_commit_speedup=%.2f\n", (check_base + commit_base) / overlapped);
  if (sink < 0) std::printf("never\n");  // keeps the measured work from being optimised away
}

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
  scanfolder::ScanManifest manifest;
  manifest.images = images;
  scanfolder::ScanFolder folder = scanfolder::ScanFolder::create(dir, manifest);
  const capture::ScanSummary s = capture::run_capture(folder, turntable, camera, {});
  if (!s.complete) {
    fs::remove_all(dir);
    std::fprintf(stderr, "bench-capture: the scan did not complete\n");
    return 1;
  }
  // The parts are what the fakes really spent: motion and settle, exposure and transfer.
  const double parts = board.motion_seconds() + camera.seconds;
  std::printf("images=%d\n", images);
  std::printf("profile_steps_per_rev=%u\nprofile_settle_ms=%u\n", p.steps_per_platter_rev(),
              p.settle_ms);
  std::printf("shot_cycle_ms=%.2f\n", 1000 * s.seconds / images);
  std::printf("shot_parts_ms=%.2f\n", 1000 * parts / images);
  std::printf("shot_move_settle_ms=%.2f\n", 1000 * board.motion_seconds() / images);
  std::printf("shot_exposure_transfer_ms=%.2f\n", 1000 * camera.seconds / images);
  std::printf("host_overhead_ms=%.2f\n", 1000 * (s.seconds - parts) / images);
  std::printf("host_overhead_ratio=%.4f\n", (s.seconds - parts) / parts);
  std::printf("host_overhead_target=0.05\n");
  // Where the overhead went, from the loop's own phase clocks: noticing `@done` late (the link),
  // and the shot's own steps between image received and next MOVE (check, commit, log).
  std::printf("overhead_board_link_ms=%.2f\n",
              1000 * (s.phases.move - board.motion_seconds()) / images);
  std::printf("overhead_shot_steps_ms=%.2f\n", 1000 * s.phases.host / images);
  std::printf("capture_s=%.2f\ncapture_parts_s=%.2f\n", s.seconds, parts);
  std::printf("capture_vs_parts_ratio=%.4f\n", s.seconds / parts);
  host_steps(camera.samples, dir / "steps");
  fs::remove_all(dir);
  return 0;
}
