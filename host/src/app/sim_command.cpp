#include "app/sim_command.h"

#include "app/sim_flags.h"

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "camera/network_socket.h"
#include "config/scan_config.h"
#include "sim/scene.h"
#include "sim/simulator.h"

namespace app {
using sim::CameraServerCounts;
using sim::SimCameraOptions;
using sim::SimOptions;
using sim::SimStats;
using sim::Simulator;
namespace {

volatile std::sig_atomic_t interrupted = 0;

void on_signal(int) {
  interrupted = 1;
}

struct SimFlags {
  SimulatorFlags simulator;
  std::string profile_path = SCANNER_DEFAULT_PROFILE;
  double stall_deg = 0;
  double duration_s = 0;
  bool no_camera = false;
  bool camera_allow_no_token = false;
};

// The one-line summary printed at exit (and read by the tests).
void print_stats(const SimStats& s, std::ostream& out) {
  out << "stats time_s=" << s.time_s << " platter_deg=" << s.platter_deg
      << " commanded_steps=" << s.commanded_steps << " lost_steps=" << s.lost_steps
      << " injected_lost_steps=" << s.injected_lost_steps << " resets=" << s.resets
      << " unplugs=" << s.unplugs << " to_board_bytes=" << s.to_board.bytes
      << " to_board_dropped=" << s.to_board.dropped
      << " to_board_corrupted=" << s.to_board.corrupted
      << " to_board_duplicated=" << s.to_board.duplicated
      << " from_board_bytes=" << s.from_board.bytes
      << " from_board_dropped=" << s.from_board.dropped
      << " from_board_corrupted=" << s.from_board.corrupted
      << " from_board_duplicated=" << s.from_board.duplicated << " stalled=" << s.stalled
      << " connections=" << s.connections << " estop=" << s.estop << std::endl;
}

int run_sim(SimFlags& flags, CLI::App& sub) {
  try {
    flags.simulator.options.profile = profile::load_profile(flags.profile_path);
    SimOptions options = simulator_options(flags.simulator);
    if (sub.count("--stall-at") > 0) options.mechanical.stall_deg = flags.stall_deg;
    options.camera.enabled = !flags.no_camera;
    sim::CameraServerOptions& server = options.camera.server;
    if (server.token.empty()) {
      if (const char* token = std::getenv(config::kCameraTokenVariable)) server.token = token;
    }
    server.allow_open_network = flags.camera_allow_no_token;
    if (options.camera.enabled && server.token.empty() && !server.allow_open_network &&
        !camera::net::is_loopback_address(server.bind_address)) {
      std::cerr << "scanhost sim: --camera-bind " << server.bind_address
                << " without a token would let anyone on that network take pictures: give one "
                   "(--camera-token, or "
                << config::kCameraTokenVariable
                << ") or pass --camera-allow-no-token to run an open camera\n";
      return 2;
    }
    Simulator simulator(options);
    // Before the lines that tell a parent the simulator is up: it may stop us right after them.
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    std::cout << "pty " << simulator.device() << "\n";
    if (!simulator.link().empty()) std::cout << "link " << simulator.link() << "\n";
    if (simulator.camera_port() != 0) {
      std::cout << "camera " << options.camera.server.bind_address << ":" << simulator.camera_port()
                << "\n";
    }
    std::cout << "mode "
              << (options.firmware_elf.empty() ? "host-core" : "firmware " + options.firmware_elf)
              << " speed " << options.speedup << std::endl;
    simulator.start();
    while (interrupted == 0 &&
           (flags.duration_s <= 0 || simulator.stats().time_s < flags.duration_s)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    simulator.stop();
    print_stats(simulator.stats(), std::cout);
    if (simulator.camera_port() != 0) {
      const CameraServerCounts cc = simulator.camera_counts();
      std::cout << "camera_stats captures=" << cc.captures << " timeouts=" << cc.timeouts
                << " refused=" << cc.refused << " corrupted=" << cc.corrupted << std::endl;
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "scanhost sim: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

void add_sim_command(CLI::App& app, int* exit_code) {
  auto flags = std::make_shared<SimFlags>();
  SimOptions& o = flags->simulator.options;
  CLI::App* sub =
      app.add_subcommand("sim", "Run the virtual turntable and camera behind a pseudo-terminal");
  sub->add_option("--profile", flags->profile_path, "Machine profile (TOML)")
      ->check(CLI::ExistingFile);
  sub->add_option("--link", o.link,
                  "Also make this symbolic link to the pty (moved on each replug)");
  sub->add_option("--duration", flags->duration_s,
                  "Stop after this many simulated seconds (default: on Ctrl-C)");
  sub->add_option("--pot", o.pot, "Potentiometer on A0, 0..1023")->check(CLI::Range(0, 1023));
  sub->add_option("--eeprom", o.eeprom_file,
                  "The chip's EEPROM image (1024 bytes): loaded at start if it exists, written on "
                  "change and at exit");
  sub->add_flag("!--no-reset-on-open", o.reset_on_open,
                "Opening the pty does not reset the board (as a UNO with its auto-reset cut)");
  auto* faults = "Faults";
  add_simulator_flags(*sub, flags->simulator, "", faults);
  sub->add_option("--estop-at", o.estop_at_s,
                  "Simulated seconds at which the e-stop button is pressed")
      ->group(faults);
  sub->add_option("--estop-for", o.estop_for_s,
                  "Seconds each e-stop press lasts (negative: for good)")
      ->group(faults);
  sub->add_option("--lose-steps", o.mechanical.lose_step_rate,
                  "Per step: the rotor slips back one electrical cycle (4 full steps)")
      ->check(CLI::Range(0.0, 1.0))
      ->group(faults);
  sub->add_option("--stall-at", flags->stall_deg,
                  "The platter jams on reaching this angle (degrees)")
      ->group(faults);
  sub->add_option("--stall-for", o.mechanical.stall_for_s,
                  "Seconds the jam lasts (default: for good)")
      ->check(CLI::NonNegativeNumber)
      ->group(faults);
  auto* camera = "Virtual camera";
  SimCameraOptions& c = o.camera;
  sub->add_flag("--no-camera", flags->no_camera, "Run without the virtual camera")->group(camera);
  sub->add_option("--camera-port", c.server.port, "TCP port of the camera server (0: any free one)")
      ->group(camera);
  sub->add_option("--camera-bind", c.server.bind_address, "Address the camera server binds to")
      ->group(camera);
  sub->add_option("--camera-token", c.server.token,
                  "Shared token the camera's clients must send (also " +
                      std::string(config::kCameraTokenVariable) + ")")
      ->group(camera);
  sub->add_flag("--camera-allow-no-token", flags->camera_allow_no_token,
                "Let a camera bound beyond loopback run without a token")
      ->group(camera);
  sub->add_option("--focal", c.settings.focal_px,
                  "Focal length, pixels at the profile's image size")
      ->check(CLI::PositiveNumber)
      ->group(camera);
  sub->add_option("--latency", c.settings.exposure.latency_s,
                  "Trigger-to-exposure latency, seconds")
      ->check(CLI::NonNegativeNumber)
      ->group(camera);
  sub->add_option("--exposure", c.settings.exposure.exposure_s, "Exposure time, seconds")
      ->check(CLI::PositiveNumber)
      ->group(camera);
  auto* mechanics = "Mechanics";
  sub->add_option("--backlash", o.platter.backlash_deg, "Gear backlash, platter degrees")
      ->check(CLI::NonNegativeNumber)
      ->group(mechanics);
  sub->add_option("--home-deg", o.platter.home_deg, "Platter angle of the home switch")
      ->group(mechanics);
  sub->add_option("--holding-torque", o.platter.holding_torque_nm, "Stepper holding torque, N·m")
      ->check(CLI::PositiveNumber)
      ->group(mechanics);
  sub->add_option("--platter-inertia", o.platter.platter_inertia_kgm2, "Platter and object, kg·m²")
      ->check(CLI::PositiveNumber)
      ->group(mechanics);
  sub->callback([flags, sub, exit_code] { *exit_code = run_sim(*flags, *sub); });
}

}  // namespace app
