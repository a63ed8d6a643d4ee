#include "app/scan_sim.h"

#include <stdlib.h>

#include <cerrno>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "camera/network_camera.h"
#include "sim/ground_truth.h"
#include "sim/simulator.h"

namespace app {
namespace {

// Passes captures through and keeps each frame's metadata: the virtual camera's ground truth
// travels there, and the shot that is kept is always the last one captured.
class RecordingCamera : public camera::Camera {
 public:
  RecordingCamera(std::unique_ptr<camera::Camera> inner,
                  std::shared_ptr<std::map<std::string, std::string>> last)
      : inner_(std::move(inner)), last_(std::move(last)) {}
  std::string describe() const override { return inner_->describe(); }
  camera::Frame capture() override {
    last_->clear();
    camera::Frame frame = inner_->capture();
    *last_ = frame.metadata;
    return frame;
  }

 private:
  std::unique_ptr<camera::Camera> inner_;
  std::shared_ptr<std::map<std::string, std::string>> last_;
};

sim::ObjectKind object_kind(const SimScanOptions& options) {
  if (!options.object.empty()) return sim::parse_object_kind(options.object);
  return std::filesystem::exists(options.bunny_ply) ? sim::ObjectKind::kBunny : sim::ObjectKind::kVase;
}

}  // namespace

SimulatedScanner::SimulatedScanner(const profile::MachineProfile& profile, const SimScanOptions& options)
    : last_metadata_(std::make_shared<std::map<std::string, std::string>>()) {
  sim::SimOptions o;
  o.profile = profile;
  o.speedup = options.speedup;
  o.firmware_elf = options.firmware_elf;
  o.seed = options.seed;
  o.serial = {options.drop, options.corrupt, options.duplicate};
  o.unplug_at_s = options.unplug_at_s;
  o.unplug_for_s = options.unplug_for_s;
  o.reset_at_s = options.reset_at_s;
  o.reset_after_steps = options.reset_after_steps;
  char dir[] = "/tmp/scanhost-sim-XXXXXX";
  if (::mkdtemp(dir) == nullptr) throw std::runtime_error(std::string("mkdtemp: ") + std::strerror(errno));
  link_dir_ = dir;
  o.link = (link_dir_ / "tty").string();  // a replugged pty is another /dev/pts/N: the link follows
  o.camera.server.port = 0;  // any free port: never a phone's, never another scan's
  o.camera.server.faults = {options.camera_timeout_rate, options.camera_refuse_rate,
                            options.camera_corrupt_rate, options.seed};
  o.camera.enabled = true;
  o.camera.settings.width = options.width;
  o.camera.settings.height = options.height;
  o.camera.scene.bunny_ply = options.bunny_ply;
  o.camera.scene.platter_diameter_mm = static_cast<float>(profile.platter_diameter_mm);
  sim::PlacedObject placed;
  placed.kind = object_kind(options);
  o.camera.scene.objects = {placed};
  try {
    simulator_ = std::make_unique<sim::Simulator>(o);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove_all(link_dir_, ignored);
    throw;
  }
  simulator_->start();
}

SimulatedScanner::~SimulatedScanner() {
  simulator_->stop();
  simulator_.reset();  // removes the link
  std::error_code ignored;
  std::filesystem::remove_all(link_dir_, ignored);
}

std::string SimulatedScanner::port() const { return simulator_->link(); }

std::unique_ptr<camera::Camera> SimulatedScanner::camera(int reply_timeout_ms) {
  camera::NetworkCameraOptions options;
  options.port = simulator_->camera_port();
  options.reply_timeout_ms = static_cast<uint32_t>(reply_timeout_ms);
  return std::make_unique<RecordingCamera>(std::make_unique<camera::NetworkCamera>(options),
                                           last_metadata_);
}

void SimulatedScanner::write_object_mesh(const std::filesystem::path& groundtruth_dir) const {
  std::filesystem::create_directories(groundtruth_dir);
  sim::write_object_mesh(simulator_->camera()->scene(), groundtruth_dir / "object.ply");
}

void SimulatedScanner::store_last_capture(const std::filesystem::path& groundtruth_dir,
                                          const std::string& stem) const {
  sim::store_ground_truth(groundtruth_dir, stem, *last_metadata_);
}

std::string SimulatedScanner::fault_summary() const {
  const sim::SimStats s = simulator_->stats();
  const sim::CameraServerCounts c = simulator_->camera_counts();
  std::ostringstream text;
  const auto wire = [&](const char* name, const sim::SerialFaultCounts& w) {
    text << " " << name << " bytes=" << w.bytes << " dropped=" << w.dropped << " corrupted=" << w.corrupted
         << " duplicated=" << w.duplicated;
  };
  text << "simulator:";
  wire("to_board", s.to_board);
  wire("from_board", s.from_board);
  text << " unplugs=" << s.unplugs << " resets=" << s.resets << " captures=" << c.captures
       << " camera_timeouts=" << c.timeouts << " camera_refused=" << c.refused
       << " camera_corrupted=" << c.corrupted;
  return text.str();
}

void add_sim_flags(CLI::App& command, SimScanOptions& o) {
  const char* group = "Simulator (with --sim)";
  command.add_option("--sim-speed", o.speedup, "Simulated seconds per wall-clock second")
      ->check(CLI::Range(0.1, 100.0))->group(group);
  command.add_option("--sim-object", o.object, "bunny (default), vase, box or plain")
      ->check(CLI::IsMember({"bunny", "vase", "box", "plain"}))->group(group);
  command.add_option("--sim-width", o.width, "The virtual camera's width (default: the profile's)")
      ->check(CLI::Range(64, 8192))->group(group);
  command.add_option("--sim-height", o.height, "The virtual camera's height (default: the profile's)")
      ->check(CLI::Range(48, 8192))->group(group);
  command.add_option("--sim-firmware", o.firmware_elf, "Run this AVR .elf in simavr, not the host-built core")
      ->check(CLI::ExistingFile)->group(group);
  command.add_option("--sim-seed", o.seed, "Seed of every random fault")->group(group);
  command.add_option("--sim-drop", o.drop, "Serial bytes dropped, per byte (both directions)")
      ->check(CLI::Range(0.0, 1.0))->group(group);
  command.add_option("--sim-corrupt", o.corrupt, "Serial bytes with one bit flipped, per byte")
      ->check(CLI::Range(0.0, 1.0))->group(group);
  command.add_option("--sim-duplicate", o.duplicate, "Serial bytes sent twice, per byte")
      ->check(CLI::Range(0.0, 1.0))->group(group);
  command.add_option("--sim-unplug-at", o.unplug_at_s, "Simulated seconds at which the USB cable is pulled")
      ->group(group);
  command.add_option("--sim-unplug-for", o.unplug_for_s, "Seconds each unplug lasts (default 2)")
      ->check(CLI::NonNegativeNumber)->group(group);
  command.add_option("--sim-reset-at", o.reset_at_s, "Simulated seconds at which the chip resets")->group(group);
  command.add_option("--sim-reset-after-steps", o.reset_after_steps,
                     "Reset the chip once the motor has made this many net steps (mid-move)")
      ->check(CLI::NonNegativeNumber)->group(group);
  command.add_option("--sim-camera-timeout-rate", o.camera_timeout_rate, "Captures never answered")
      ->check(CLI::Range(0.0, 1.0))->group(group);
  command.add_option("--sim-camera-refuse-rate", o.camera_refuse_rate, "Camera connections reset at once")
      ->check(CLI::Range(0.0, 1.0))->group(group);
  command.add_option("--sim-camera-corrupt-rate", o.camera_corrupt_rate, "Captures with a damaged JPEG")
      ->check(CLI::Range(0.0, 1.0))->group(group);
}

}  // namespace app
