#include "pipeline/scan_session.h"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <ctime>

#include "capture/camera_factory.h"
#include "capture/port_choice.h"
#include "capture/progress.h"
#include "capture/scan_loop.h"
#include "pipeline/reconstruction.h"
#include "scanfolder/scan_writer.h"
#include "sim/simulated_scanner.h"
#include "util/stop_signal.h"

namespace pipeline {
namespace {
namespace fs = std::filesystem;

nlohmann::json profile_json(const profile::MachineProfile& p, const fs::path& path) {
  return {{"file", path.string()},
          {"motor", p.motor_type == profile::MotorType::kStepper ? "stepper" : "dc"},
          {"steps_per_platter_rev", p.steps_per_platter_rev()},
          {"max_speed", p.max_speed},
          {"acceleration", p.acceleration},
          {"settle_ms", p.settle_ms},
          {"camera_distance_mm", p.camera_distance_mm},
          {"camera_height_mm", p.camera_height_mm},
          {"camera_aim_height_mm", p.camera_aim_height_mm},
          {"camera_focal_px", p.camera_focal_px},
          {"camera_image_width", p.camera_image_width},
          {"angle_sigma_deg", p.angle_sigma_deg()},
          {"platter_diameter_mm", p.platter_diameter_mm},
          {"max_object_diameter_mm", p.max_object_diameter_mm},
          {"max_object_height_mm", p.max_object_height_mm}};
}

fs::path dated_folder() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char name[40];
  std::strftime(name, sizeof name, "scan-%Y%m%d-%H%M%S", &local);
  return name;
}

// The scan log in the folder (everything) and the terminal (warnings and worse).
void start_log(const fs::path& dir) {
  auto file = std::make_shared<spdlog::sinks::basic_file_sink_mt>((dir / "scan.log").string());
  auto console = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  console->set_level(spdlog::level::warn);
  auto logger = std::make_shared<spdlog::logger>("scan", spdlog::sinks_init_list{file, console});
  logger->set_level(spdlog::level::debug);
  logger->flush_on(spdlog::level::info);
  spdlog::set_default_logger(logger);
}

// Until the scan folder exists: warnings and worse on the terminal. Also restores that after a
// scan.
void console_log() {
  auto console = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  auto logger = std::make_shared<spdlog::logger>("scanhost", console);
  logger->set_level(spdlog::level::warn);
  spdlog::set_default_logger(logger);
}

struct ConsoleLogAfter {
  ~ConsoleLogAfter() { console_log(); }
};

void print_summary(const capture::ScanSummary& s, const scanfolder::ScanFolder& folder,
                   const capture::Turntable& turntable, std::ostream& out) {
  out << (s.complete      ? "scan complete: "
          : s.interrupted ? "scan interrupted: "
                          : "scan stopped: ")
      << folder.next_index() << "/" << folder.manifest().images << " shots in "
      << folder.dir().string() << "\n  this run: " << s.taken << " shots, " << s.reshoots
      << " re-shoots, " << s.seconds << " s; largest angle error " << s.max_angle_error_deg
      << "°\n  board: " << turntable.retransmissions() << " retransmissions, "
      << turntable.reconnects() << " reconnects, " << turntable.firmware_resets()
      << " firmware resets\n";
  if (!s.complete)
    out << "  continue with: scanhost scan --resume " << folder.dir().string() << "\n";
}

}  // namespace

int run_scan(const ScanJob& job, ScanParts parts, std::ostream& out, std::ostream& err) {
  const config::ScanConfig& c = job.config;
  const util::StopSignals signals;
  console_log();
  const ConsoleLogAfter restore_log;
  const std::function<bool()> stop =
      parts.stop_requested ? parts.stop_requested : std::function<bool()>(util::stop_requested);
  std::optional<scanfolder::ScanFolder> folder;
  std::unique_ptr<sim::SimulatedScanner>
      simulator;  // outlives the turntable and camera that use it
  try {
    if (job.simulator) {
      simulator = std::make_unique<sim::SimulatedScanner>(*job.simulator);
      if (!parts.link) parts.link = capture::make_serial_link(simulator->port(), c.baud);
      if (!parts.camera) parts.camera = simulator->camera(c.camera.timeout_ms);
    }
    if (!job.resume.empty()) {
      folder = scanfolder::ScanFolder::open_for_resume(job.resume);
      if (job.images_asked && *job.images_asked != folder->manifest().images) {
        err << "scanhost scan: --images " << *job.images_asked << " differs from the "
            << folder->manifest().images << " of the scan being resumed\n";
        return 2;
      }
      if (folder->complete()) {
        out << job.resume.string() << " is complete (" << folder->next_index()
            << " shots): nothing to do\n";
        return 0;
      }
    }
    if (!parts.camera) parts.camera = capture::open_camera(c.camera);
    if (!parts.link) {
      parts.link =
          capture::make_serial_link(capture::choose_port(c.port, serial::list_ports()), c.baud);
    }
    capture::TurntableOptions table_options;
    table_options.boot_timeout_ms =
        parts.boot_timeout_ms >= 0 ? parts.boot_timeout_ms : c.motion.boot_timeout_ms;
    table_options.move_timeout_ms = c.motion.move_timeout_ms;
    table_options.tolerance_deg = c.motion.position_tolerance_deg;
    table_options.stop_requested = stop;
    capture::Turntable turntable(std::move(parts.link), table_options);
    const bool resuming = folder && !folder->shots().empty();
    const std::string identity =
        turntable.connect(resuming ? folder->shots().back().board_session : 0);
    const bool frame_lost = resuming && !turntable.session_continued();
    if (frame_lost && !folder->manifest().homed) {
      err << "scanhost scan: the board restarted since shot " << folder->next_index() - 1
          << " was taken (an UNO resets when its port is opened), so it no longer knows the "
             "platter's angle, and this scan did not start at the home switch: its remaining "
             "shots cannot be taken at the scan's angles. The folder is unchanged. Start a new "
             "scan, with --home so that a resume can find the angles again.\n";
      return 1;
    }
    if (frame_lost) {
      out << "the board restarted since shot " << folder->next_index() - 1
          << ": homing again, so the remaining shots are at the scan's angles\n";
    }
    if (!folder) {
      scanfolder::ScanManifest manifest;
      manifest.images = c.images;
      manifest.start_deg = c.start_deg;
      manifest.direction = c.direction;
      manifest.mode = c.mode;
      manifest.camera = parts.camera->describe();
      manifest.board = identity;
      manifest.profile = profile_json(job.machine, c.profile);
      manifest.created = scanfolder::utc_timestamp(std::chrono::system_clock::now());
      manifest.homed = c.motion.home;
      folder = scanfolder::ScanFolder::create(job.out.empty() ? dated_folder() : job.out, manifest);
    }
    start_log(folder->dir());
    if (simulator) simulator->write_object_mesh(folder->dir() / "groundtruth");
    spdlog::info("scan {} with {} on {}, board {}", folder->dir().string(),
                 parts.camera->describe(), turntable.command("STATUS").raw, identity);

    capture::Progress progress(err, folder->manifest().images, isatty(STDERR_FILENO) != 0);
    capture::ScanOptions options;
    options.settle_ms = c.motion.settle_ms;
    options.reshoots = c.shots.reshoots;
    options.checks = {c.shots.min_sharpness_ratio, c.shots.min_level, c.shots.max_level,
                      c.shots.max_clipped};
    options.spin_rpm = c.motion.spin_rpm;
    // A resumed homed scan homes again unless the board kept its session.
    options.home = folder->manifest().homed ? (c.motion.home || !resuming || frame_lost)
                                            : c.motion.home && !resuming;
    options.stop_requested = stop;
    int taken = 0;
    options.on_shot = [&](const scanfolder::ScanFolder& f, double seconds) {
      if (simulator) {
        simulator->store_last_capture(f.dir() / "groundtruth",
                                      fs::path(f.shots().back().file).stem().string());
      }
      progress.update(f.next_index(), ++taken, f.shots().back().commanded_deg, seconds);
    };
    const capture::ScanSummary summary =
        capture::run_capture(*folder, turntable, *parts.camera, options);
    progress.finish();
    print_summary(summary, *folder, turntable, out);
    if (simulator) {
      out << "  " << simulator->fault_summary() << "\n";
      spdlog::info("{}", simulator->fault_summary());
    }
    spdlog::info("{} of {} shots, {} re-shoots", folder->next_index(), folder->manifest().images,
                 summary.reshoots);
    if (summary.interrupted) return 130;
  } catch (const config::ConfigError& e) {
    err << "scanhost scan: " << e.what() << "\n";
    return 2;
  } catch (const capture::AlarmLatched& e) {
    err << "scanhost scan: " << e.what() << "\n";
    if (folder) spdlog::error("{}", e.what());
    err << "  1. scanhost board clear\n";
    if (folder && folder->manifest().homed) {
      err << "  2. scanhost scan --resume " << folder->dir().string()
          << "   (it homes again: steps may have been lost; the folder keeps its "
          << folder->next_index() << " whole shots)\n";
    } else if (folder) {
      err << "  2. a new scan, with --home: this one did not start at the home switch, and "
             "after an alarm the platter's angle is not known (its "
          << folder->next_index() << " shots stay in " << folder->dir().string() << ")\n";
    }
    return 1;
  } catch (const util::Interrupted&) {
    err << "scanhost scan: interrupted";
    if (folder) {
      err << "; the folder keeps its " << folder->next_index()
          << " whole shots; continue with: scanhost scan --resume " << folder->dir().string();
    }
    err << "\n";
    return 130;
  } catch (const std::exception& e) {
    err << "scanhost scan: " << e.what() << "\n";
    if (folder) {
      spdlog::error("{}", e.what());
      err << "  the folder keeps its " << folder->next_index() << " whole shots; continue with: "
          << "scanhost scan --resume " << folder->dir().string() << "\n";
    }
    return 1;
  }
  if (!c.reconstruct) return 0;
  ReconstructCommand reconstruct;
  reconstruct.input = folder->dir();
  reconstruct.interactive = job.interactive;
  return run_reconstruct(reconstruct, out, err);
}

}  // namespace pipeline
