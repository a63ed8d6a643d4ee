// `scanhost scan --sim`: the built-in simulator in this process (the firmware core on a virtual
// turntable behind a pty, its virtual camera behind the network camera protocol), reached through
// the same serial and network camera code as real hardware, and the ground truth it knows.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "camera/camera.h"
#include "sim/simulator.h"

namespace sim {

class SimulatedScanner {
 public:
  // Starts the simulator of `options` (as the command line made them; the pty's link and the
  // camera's port are chosen here); throws std::runtime_error saying why it cannot.
  explicit SimulatedScanner(SimOptions options);
  ~SimulatedScanner();

  // The pty to open as the board's serial port.
  std::string port() const;
  // A network camera client of the virtual camera, allowing capture_timeout_ms for each
  // capture; it keeps the metadata of its last frame.
  std::unique_ptr<camera::Camera> camera(int capture_timeout_ms);
  // groundtruth/object.ply: the object's mesh in the platter frame.
  void write_object_mesh(const std::filesystem::path& groundtruth_dir) const;
  // groundtruth/cameras/<stem>.json and masks/<stem>.png of the camera's last frame.
  void store_last_capture(const std::filesystem::path& groundtruth_dir,
                          const std::string& stem) const;
  // What the simulator did: its faults as counted ("simulator: to_board dropped=... resets=...").
  std::string fault_summary() const;

 private:
  std::filesystem::path link_dir_;  // holds the pty's stable link
  std::unique_ptr<Simulator> simulator_;
  std::shared_ptr<std::map<std::string, std::string>> last_metadata_;
};

}  // namespace sim
