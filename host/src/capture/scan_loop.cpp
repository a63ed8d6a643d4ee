#include "capture/scan_loop.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <optional>
#include <thread>

namespace capture {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Sleeps `ms`, waking early (and throwing) when a stop is requested.
void settle(int ms, const ScanOptions& options) {
  const auto end = Clock::now() + std::chrono::milliseconds(ms);
  while (Clock::now() < end) {
    if (options.stop_requested()) throw Interrupted();
    std::this_thread::sleep_for(
        std::min(std::chrono::milliseconds(20),
                 std::chrono::duration_cast<std::chrono::milliseconds>(end - Clock::now())));
  }
}

// Triggers up to 1 + reshoots times until a shot passes the checks, then commits it.
void shoot(scanfolder::ScanFolder& folder, const Turntable& turntable, camera::Camera& camera,
           ShotChecker& checker, const ScanOptions& options, double commanded,
           std::optional<double> reported, ScanSummary& summary) {
  scanfolder::ShotRecord record;
  record.board_session = turntable.session();
  record.index = folder.next_index();
  record.commanded_deg = commanded;
  record.reported_deg = reported;
  record.camera = camera.describe();
  for (int attempt = 0; attempt <= options.reshoots; ++attempt) {
    if (options.stop_requested()) throw Interrupted();
    if (attempt > 0) ++summary.reshoots;
    const auto triggered = std::chrono::system_clock::now();
    const auto start = Clock::now();
    camera::Frame frame;
    try {
      frame = camera.capture();
    } catch (const camera::CameraError& e) {
      summary.phases.capture += since(start);
      record.rejected.push_back(e.what());
      spdlog::warn("shot {} at {:.3f}°: camera: {}", record.index, commanded, e.what());
      continue;
    }
    summary.phases.capture += since(start);
    scanfolder::StagedImage staged =
        folder.stage(frame.encoded, frame.extension);  // fsyncs during the check
    const ShotQuality quality = measure_shot(frame.encoded);
    if (const std::optional<std::string> problem = checker.problem(quality)) {
      record.rejected.push_back(*problem);
      spdlog::warn("shot {} at {:.3f}°: {}", record.index, commanded, *problem);
      continue;
    }
    record.triggered_at = scanfolder::utc_timestamp(triggered);
    record.received_at = scanfolder::utc_timestamp(triggered + (Clock::now() - start));
    record.sharpness = quality.sharpness;
    record.mean_level = quality.mean_level;
    record.attempts = attempt + 1;
    folder.commit(record, std::move(staged));
    checker.accept(quality.sharpness);
    ++summary.taken;
    if (reported) {
      summary.max_angle_error_deg =
          std::max(summary.max_angle_error_deg, std::fabs(*reported - commanded));
    }
    spdlog::info("shot {} at {:.3f}° (reported {}) kept after {} tries, sharpness {:.1f}",
                 record.index, commanded, reported ? std::to_string(*reported) : "-",
                 record.attempts, quality.sharpness);
    return;
  }
  std::string reasons;
  for (const std::string& r : record.rejected) reasons += "; " + r;
  throw ShotFailed("shot " + std::to_string(record.index) + " at " + std::to_string(commanded) +
                   "°: no usable image after " + std::to_string(options.reshoots + 1) + " tries" +
                   reasons);
}

void capture_stepped(scanfolder::ScanFolder& folder, Turntable& turntable, camera::Camera& camera,
                     ShotChecker& checker, const ScanOptions& options, ScanSummary& summary,
                     Clock::time_point run_start) {
  while (!folder.complete()) {
    const double commanded = folder.manifest().commanded_deg(folder.next_index());
    auto start = Clock::now();
    const double reported = turntable.move_to(commanded);
    summary.phases.move += since(start);
    start = Clock::now();
    settle(options.settle_ms, options);
    summary.phases.settle += since(start);
    shoot(folder, turntable, camera, checker, options, commanded, reported, summary);
    options.on_shot(folder, since(run_start));
  }
}

// Signed distance from `target` to `position` along the direction of travel, wrapped to
// [-180, 180): the platter crosses the target when this goes from negative to non-negative.
double ahead_of(double position, double target, int direction) {
  const double d = std::fmod(direction * (position - target), 360.0);
  const double wrapped = d < -180 ? d + 360 : (d >= 180 ? d - 360 : d);
  return wrapped;
}

void capture_continuous(scanfolder::ScanFolder& folder, Turntable& turntable,
                        camera::Camera& camera, ShotChecker& checker, const ScanOptions& options,
                        ScanSummary& summary, Clock::time_point run_start) {
  const int direction = folder.manifest().direction;
  turntable.spin(direction * options.spin_rpm);
  const int position_timeout_ms = 5000;
  std::optional<double> previous;
  while (!folder.complete()) {
    const std::optional<double> position = turntable.next_position(position_timeout_ms);
    if (!position) throw board::ProtocolError("no @pos events from the spinning turntable");
    const double target = folder.manifest().commanded_deg(folder.next_index());
    const double now = ahead_of(*position, target, direction);
    const double half_step = 180.0 / folder.manifest().images;
    const bool crossed =
        now >= 0 &&
        (previous ? ahead_of(*previous, target, direction) < 0 && now < 90 : now < half_step);
    previous = position;
    if (!crossed) continue;
    try {
      ScanOptions once = options;
      once.reshoots = 0;  // the platter moves on: a failed shot waits for the next turn
      shoot(folder, turntable, camera, checker, once, target, *position, summary);
      options.on_shot(folder, since(run_start));
    } catch (const ShotFailed& e) {
      ++summary.reshoots;
      spdlog::warn("{}: trying again on the next turn", e.what());
    }
  }
}

}  // namespace

ScanSummary run_capture(scanfolder::ScanFolder& folder, Turntable& turntable,
                        camera::Camera& camera, const ScanOptions& options) {
  ScanSummary summary;
  const auto start = Clock::now();
  ShotChecker checker(options.checks);
  for (const scanfolder::ShotRecord& shot : folder.shots()) checker.accept(shot.sharpness);
  try {
    if (!folder.complete()) {
      if (options.home) turntable.home();
      if (folder.manifest().mode == "continuous") {
        capture_continuous(folder, turntable, camera, checker, options, summary, start);
      } else {
        capture_stepped(folder, turntable, camera, checker, options, summary, start);
      }
      turntable.stop();
    }
  } catch (const Interrupted&) {
    turntable.stop();
    summary.interrupted = true;
  } catch (const AlarmLatched&) {
    turntable.stop();
    turntable.forget_session();
    throw;
  } catch (...) {
    turntable.stop();
    throw;
  }
  summary.complete = folder.complete();
  summary.seconds = since(start);
  summary.phases.host = std::max(
      0.0, summary.seconds - summary.phases.move - summary.phases.settle - summary.phases.capture);
  return summary;
}

}  // namespace capture
