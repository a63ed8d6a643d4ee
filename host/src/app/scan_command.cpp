#include "app/scan_command.h"

#include <unistd.h>

#include <cstdlib>
#include <iostream>

#include "profile/machine_profile.h"

namespace app {
namespace {
namespace fs = std::filesystem;

template <typename T>
void override_with(const std::optional<T>& flag, T* value) {
  if (flag) *value = *flag;
}

}  // namespace

config::ScanConfig resolve_config(const ScanRequest& r) {
  config::ScanConfig c;
  c.profile = SCANNER_DEFAULT_PROFILE;
  if (!r.config_file.empty()) config::load_scan_config(r.config_file, &c);
  if (const char* token = std::getenv(config::kCameraTokenVariable)) c.camera.token = token;
  override_with(r.camera_token, &c.camera.token);
  if (r.profile) c.profile = *r.profile;
  override_with(r.port, &c.port);
  override_with(r.mode, &c.mode);
  override_with(r.images, &c.images);
  override_with(r.baud, &c.baud);
  override_with(r.start_deg, &c.start_deg);
  override_with(r.settle_ms, &c.motion.settle_ms);
  override_with(r.spin_rpm, &c.motion.spin_rpm);
  override_with(r.reshoots, &c.shots.reshoots);
  override_with(r.camera, &c.camera.backend);
  override_with(r.camera_address, &c.camera.address);
  override_with(r.camera_source, &c.camera.source);
  override_with(r.camera_folder, &c.camera.folder);
  override_with(r.gpio_chip, &c.camera.gpio_chip);
  override_with(r.gpio_line, &c.camera.gpio_line);
  override_with(r.pulse_ms, &c.camera.pulse_ms);
  override_with(r.camera_timeout_ms, &c.camera.timeout_ms);
  if (r.direction) c.direction = config::parse_direction(*r.direction, "--direction");
  if (r.home) c.motion.home = true;
  if (r.active_low) c.camera.active_low = true;
  if (r.keep_on_card) c.camera.keep_on_card = true;
  if (r.no_reconstruct) c.reconstruct = false;
  config::validate(c);
  return c;
}

int run_scan(const ScanRequest& request, ScanParts parts, std::ostream& out, std::ostream& err) {
  pipeline::ScanJob job;
  try {
    job.config = resolve_config(request);
    job.machine = profile::load_profile(job.config.profile);
  } catch (const std::exception& e) {
    err << "scanhost scan: " << e.what() << "\n";
    return 2;
  }
  job.out = request.out;
  job.resume = request.resume;
  job.interactive = &out == &std::cout && isatty(STDOUT_FILENO) != 0;
  if (!request.resume.empty()) job.images_asked = request.images;
  if (request.sim) {
    SimulatorFlags flags = request.sim_flags;
    flags.options.profile = job.machine;
    job.simulator = simulator_options(flags);
  }
  return pipeline::run_scan(job, std::move(parts), out, err);
}

void add_scan_command(CLI::App& app, int* exit_code) {
  auto r = std::make_shared<ScanRequest>();
  CLI::App* sub =
      app.add_subcommand("scan", "Capture evenly spaced images of the object on the turntable");
  sub->add_option("--config", r->config_file, "Scan configuration (TOML); flags override it")
      ->check(CLI::ExistingFile);
  sub->add_option("--images,-n", r->images, "Number of evenly spaced shots over 360° (default 80)");
  sub->add_option("--out,-o", r->out, "Scan folder to create (default: ./scan-YYYYMMDD-HHMMSS)");
  sub->add_option("--resume", r->resume, "Continue the scan folder DIR at its first missing shot")
      ->check(CLI::ExistingDirectory)
      ->excludes("--out");
  sub->add_flag("--sim", r->sim, "Scan the built-in simulator instead of a board");
  add_simulator_flags(*sub, r->sim_flags, "sim-", "Simulator (with --sim)");
  sub->add_option("--port", r->port, "Board's serial port, or auto (default): the one board found");
  sub->add_option("--baud", r->baud, "Serial speed (default 115200)");
  sub->add_option("--profile", r->profile, "Machine profile (TOML)");
  sub->add_option("--start-deg", r->start_deg, "Angle of the first shot (default 0)");
  sub->add_option("--direction", r->direction, "ccw (default) or cw, seen from above");
  sub->add_option("--mode", r->mode,
                  "step (default): stop at each angle; continuous: spin and shoot on @pos");
  sub->add_option("--spin-rpm", r->spin_rpm, "Platter speed in continuous mode (default 1)");
  sub->add_flag("--home", r->home, "Seek the home switch before the first shot");
  sub->add_option("--settle-ms", r->settle_ms, "Extra wait after the board's @done (default 0)");
  sub->add_option("--reshoots", r->reshoots, "Re-shoots of a failed or rejected shot (default 3)");
  sub->add_option("--camera", r->camera, "network (default), opencv, gphoto2, gpio or folder");
  sub->add_option("--camera-address", r->camera_address, "network camera host:port");
  sub->add_option("--camera-token", r->camera_token,
                  "network: the camera's token (better: SCANHOST_CAMERA_TOKEN, not seen by ps)");
  sub->add_option("--camera-source", r->camera_source,
                  "opencv: device (0, /dev/video0), stream URL or file");
  sub->add_option("--camera-folder", r->camera_folder,
                  "folder: images to import; gpio: pickup folder");
  sub->add_option("--gpio-chip", r->gpio_chip, "gpio: chip (default gpiochip0)");
  sub->add_option("--gpio-line", r->gpio_line, "gpio: line offset (default 17)");
  sub->add_option("--pulse-ms", r->pulse_ms, "gpio: shutter pulse (default 100)");
  sub->add_flag("--active-low", r->active_low, "gpio: the shutter line is active low");
  sub->add_flag("--keep-on-card", r->keep_on_card,
                "gphoto2: leave each shot on the memory card too");
  sub->add_option("--camera-timeout-ms", r->camera_timeout_ms,
                  "One capture's time limit (default 15000)");
  sub->add_flag("--no-reconstruct", r->no_reconstruct,
                "Capture only; run `scanhost reconstruct` later");
  sub->callback([r, exit_code] { *exit_code = run_scan(*r, ScanParts{}, std::cout, std::cerr); });
}

}  // namespace app
