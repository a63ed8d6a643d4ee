#include "sim/sim_command.h"

#include <chrono>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "sim/scene.h"
#include "sim/simulator.h"

namespace sim {
namespace {

volatile std::sig_atomic_t interrupted = 0;

void on_signal(int) { interrupted = 1; }

struct SimFlags {
  SimOptions options;
  std::string profile_path = SCANNER_MACHINE_PROFILE;
  double stall_deg = 0;
  double duration_s = 0;
  bool no_camera = false;
  std::vector<std::string> objects;
  std::string bunny = SCANNER_DATA_DIR "/meshes/bunny.ply";
};

// The scene's objects from --object names, side by side on the platter; the bunny by default
// when its PLY is there, else the vase.
void configure_camera(SimFlags& flags) {
  SimCameraOptions& c = flags.options.camera;
  c.enabled = !flags.no_camera;
  if (!c.enabled) return;
  c.scene.bunny_ply = flags.bunny;
  c.server.faults.seed = flags.options.seed;
  c.scene.platter_diameter_mm = static_cast<float>(flags.options.profile.platter_diameter_mm);
  if (flags.objects.empty()) flags.objects.push_back(std::filesystem::exists(flags.bunny) ? "bunny" : "vase");
  c.scene.objects.clear();
  const float spacing = 90.0f;
  for (size_t i = 0; i < flags.objects.size(); ++i) {
    PlacedObject placed;
    placed.kind = parse_object_kind(flags.objects[i]);
    const float x = spacing * (static_cast<float>(i) - (flags.objects.size() - 1) / 2.0f);
    placed.offset_mm = Eigen::Vector2f(x, 0);
    c.scene.objects.push_back(placed);
  }
}

// The one-line summary printed at exit (and read by the tests).
void print_stats(const SimStats& s, std::ostream& out) {
  out << "stats time_s=" << s.time_s << " platter_deg=" << s.platter_deg
      << " commanded_steps=" << s.commanded_steps << " lost_steps=" << s.lost_steps
      << " injected_lost_steps=" << s.injected_lost_steps << " resets=" << s.resets
      << " unplugs=" << s.unplugs << " to_board_bytes=" << s.to_board.bytes
      << " to_board_dropped=" << s.to_board.dropped << " to_board_corrupted=" << s.to_board.corrupted
      << " to_board_duplicated=" << s.to_board.duplicated << " from_board_bytes=" << s.from_board.bytes
      << " from_board_dropped=" << s.from_board.dropped
      << " from_board_corrupted=" << s.from_board.corrupted
      << " from_board_duplicated=" << s.from_board.duplicated << " stalled=" << s.stalled
      << " connections=" << s.connections << " estop=" << s.estop << std::endl;
}

int run_sim(SimFlags& flags, CLI::App& sub) {
  try {
    flags.options.profile = profile::load_profile(flags.profile_path);
    if (sub.count("--stall-at") > 0) flags.options.mechanical.stall_deg = flags.stall_deg;
    configure_camera(flags);
    Simulator simulator(flags.options);
    // Before the lines that tell a parent the simulator is up: it may stop us right after them.
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    std::cout << "pty " << simulator.device() << "\n";
    if (!simulator.link().empty()) std::cout << "link " << simulator.link() << "\n";
    if (simulator.camera_port() != 0) {
      std::cout << "camera " << flags.options.camera.server.bind_address << ":" << simulator.camera_port()
                << "\n";
    }
    std::cout << "mode " << (flags.options.firmware_elf.empty() ? "host-core" : "firmware " + flags.options.firmware_elf)
              << " speed " << flags.options.speedup << std::endl;
    simulator.start();
    while (interrupted == 0 && (flags.duration_s <= 0 || simulator.stats().time_s < flags.duration_s)) {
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
  SimOptions& o = flags->options;
  CLI::App* sub = app.add_subcommand("sim", "Run the virtual turntable and camera behind a pseudo-terminal");
  sub->add_option("--profile", flags->profile_path, "Machine profile (TOML)")->check(CLI::ExistingFile);
  sub->add_option("--link", o.link, "Also make this symbolic link to the pty (moved on each replug)");
  sub->add_option("--speed", o.speedup, "Speed-up: simulated seconds per wall-clock second")
      ->check(CLI::Range(0.01, 1000.0));
  sub->add_option("--firmware", o.firmware_elf, "Run this AVR .elf in simavr instead of the host-built core")
      ->check(CLI::ExistingFile);
  sub->add_option("--duration", flags->duration_s, "Stop after this many simulated seconds (default: on Ctrl-C)");
  sub->add_option("--seed", o.seed, "Seed of every random fault");
  sub->add_option("--pot", o.pot, "Potentiometer on A0, 0..1023")->check(CLI::Range(0, 1023));
  sub->add_option("--eeprom", o.eeprom_file,
                  "The chip's EEPROM image (1024 bytes): loaded at start if it exists, written on change and at exit");
  sub->add_flag("!--no-reset-on-open", o.reset_on_open,
                "Opening the pty does not reset the board (as a UNO with its auto-reset cut)");
  auto* faults = "Faults";
  sub->add_option("--drop", o.serial.drop, "Serial bytes dropped, per byte (both directions)")
      ->check(CLI::Range(0.0, 1.0))->group(faults);
  sub->add_option("--corrupt", o.serial.corrupt, "Serial bytes with one bit flipped, per byte")
      ->check(CLI::Range(0.0, 1.0))->group(faults);
  sub->add_option("--duplicate", o.serial.duplicate, "Serial bytes sent twice, per byte")
      ->check(CLI::Range(0.0, 1.0))->group(faults);
  sub->add_option("--unplug-at", o.unplug_at_s, "Simulated seconds at which the USB cable is pulled")
      ->group(faults);
  sub->add_option("--unplug-for", o.unplug_for_s, "Seconds each unplug lasts")
      ->check(CLI::NonNegativeNumber)->group(faults);
  sub->add_option("--reset-at", o.reset_at_s, "Simulated seconds at which the chip resets")->group(faults);
  sub->add_option("--reset-after-steps", o.reset_after_steps,
                  "Reset the chip once the motor has made this many net steps (a reset mid-move)")
      ->check(CLI::NonNegativeNumber)->group(faults);
  sub->add_option("--estop-at", o.estop_at_s, "Simulated seconds at which the e-stop button is pressed")
      ->group(faults);
  sub->add_option("--estop-for", o.estop_for_s, "Seconds each e-stop press lasts (negative: for good)")
      ->group(faults);
  sub->add_option("--lose-steps", o.mechanical.lose_step_rate,
                  "Per step: the rotor slips back one electrical cycle (4 full steps)")
      ->check(CLI::Range(0.0, 1.0))->group(faults);
  sub->add_option("--stall-at", flags->stall_deg, "The platter jams on reaching this angle (degrees)")
      ->group(faults);
  sub->add_option("--stall-for", o.mechanical.stall_for_s, "Seconds the jam lasts (default: for good)")
      ->check(CLI::NonNegativeNumber)->group(faults);
  auto* camera = "Virtual camera";
  SimCameraOptions& c = o.camera;
  sub->add_flag("--no-camera", flags->no_camera, "Run without the virtual camera")->group(camera);
  sub->add_option("--camera-port", c.server.port, "TCP port of the camera server (0: any free one)")
      ->group(camera);
  sub->add_option("--camera-bind", c.server.bind_address, "Address the camera server binds to")->group(camera);
  sub->add_option("--camera-token", c.server.token, "Shared token the camera's clients must send")
      ->group(camera);
  sub->add_option("--object", flags->objects, "Objects on the platter: bunny, vase, box, plain (low texture)")
      ->group(camera);
  sub->add_option("--bunny", flags->bunny, "The bunny's PLY mesh")->group(camera);
  sub->add_option("--width", c.settings.width, "Image width (default: the profile's image_width)")
      ->check(CLI::Range(64, 8192))->group(camera);
  sub->add_option("--height", c.settings.height, "Image height (default: the profile's; or kept in aspect)")
      ->check(CLI::Range(48, 8192))->group(camera);
  sub->add_option("--focal", c.settings.focal_px, "Focal length, pixels at the profile's image size")
      ->check(CLI::PositiveNumber)->group(camera);
  sub->add_option("--latency", c.settings.exposure.latency_s, "Trigger-to-exposure latency, seconds")
      ->check(CLI::NonNegativeNumber)->group(camera);
  sub->add_option("--exposure", c.settings.exposure.exposure_s, "Exposure time, seconds")
      ->check(CLI::PositiveNumber)->group(camera);
  sub->add_option("--camera-timeout-rate", c.server.faults.timeout_rate, "Captures never answered, per request")
      ->check(CLI::Range(0.0, 1.0))->group(faults);
  sub->add_option("--camera-refuse-rate", c.server.faults.refuse_rate, "Connections reset at once, per connection")
      ->check(CLI::Range(0.0, 1.0))->group(faults);
  sub->add_option("--camera-corrupt-rate", c.server.faults.corrupt_rate, "Captures with a damaged JPEG")
      ->check(CLI::Range(0.0, 1.0))->group(faults);
  auto* mechanics = "Mechanics";
  sub->add_option("--backlash", o.platter.backlash_deg, "Gear backlash, platter degrees")
      ->check(CLI::NonNegativeNumber)->group(mechanics);
  sub->add_option("--home-deg", o.platter.home_deg, "Platter angle of the home switch")->group(mechanics);
  sub->add_option("--holding-torque", o.platter.holding_torque_nm, "Stepper holding torque, N·m")
      ->check(CLI::PositiveNumber)->group(mechanics);
  sub->add_option("--platter-inertia", o.platter.platter_inertia_kgm2, "Platter and object, kg·m²")
      ->check(CLI::PositiveNumber)->group(mechanics);
  sub->callback([flags, sub, exit_code] { *exit_code = run_sim(*flags, *sub); });
}

}  // namespace sim
