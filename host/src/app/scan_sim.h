// `scanhost scan --sim`: the built-in simulator in this process (the firmware core on a virtual
// turntable behind a pty, its virtual camera behind the network camera protocol), reached through
// the same serial and network camera code as real hardware, and the ground truth it knows.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "camera/camera.h"
#include "profile/machine_profile.h"

namespace sim {
class Simulator;
}

namespace app {

// What `scan --sim` simulates, faults included (the flags of `scanhost sim`, prefixed `--sim-`).
struct SimScanOptions {
  double speedup = 1;       // simulated seconds per wall-clock second
  std::string object;       // bunny (default when the mesh is there), vase, box or plain
  std::filesystem::path bunny_ply;
  int width = 0, height = 0;  // the virtual camera's resolution; 0: the profile's
  std::string firmware_elf;   // the real .elf in simavr; "" runs the host-built core
  uint64_t seed = 1;          // of every random fault
  double drop = 0, corrupt = 0, duplicate = 0;  // serial faults, per byte, both directions
  std::vector<double> unplug_at_s;              // simulated seconds of USB unplugs...
  double unplug_for_s = 2;                      // ...each this long
  std::vector<double> reset_at_s;               // simulated seconds of chip resets
  int64_t reset_after_steps = -1;               // one reset once the motor made this many steps
  double camera_timeout_rate = 0, camera_refuse_rate = 0, camera_corrupt_rate = 0;  // per capture
};

// Registers the `--sim-*` options of `scanhost scan` on `command`, filling `options`.
void add_sim_flags(CLI::App& command, SimScanOptions& options);

class SimulatedScanner {
 public:
  // Starts the simulator; throws std::runtime_error saying why it cannot.
  SimulatedScanner(const profile::MachineProfile& profile, const SimScanOptions& options);
  ~SimulatedScanner();

  // The pty to open as the board's serial port.
  std::string port() const;
  // A network camera client of the virtual camera, waiting up to reply_timeout_ms for each
  // capture; it keeps the metadata of its last frame.
  std::unique_ptr<camera::Camera> camera(int reply_timeout_ms);
  // groundtruth/object.ply: the object's mesh in the platter frame.
  void write_object_mesh(const std::filesystem::path& groundtruth_dir) const;
  // groundtruth/cameras/<stem>.json and masks/<stem>.png of the camera's last frame.
  void store_last_capture(const std::filesystem::path& groundtruth_dir, const std::string& stem) const;
  // What the simulator did: its faults as counted ("simulator: to_board dropped=... resets=...").
  std::string fault_summary() const;

 private:
  std::filesystem::path link_dir_;  // holds the pty's stable link
  std::unique_ptr<sim::Simulator> simulator_;
  std::shared_ptr<std::map<std::string, std::string>> last_metadata_;
};

}  // namespace app
