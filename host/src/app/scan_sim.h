// `scanhost scan --sim`: the built-in simulator in this process (the firmware core on a virtual
// turntable behind a pty, its virtual camera behind the network camera protocol), reached through
// the same serial and network camera code as real hardware, and the ground truth it knows.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "camera/camera.h"
#include "profile/machine_profile.h"

namespace sim {
class Simulator;
}

namespace app {

struct SimScanOptions {
  double speedup = 1;       // simulated seconds per wall-clock second
  std::string object;       // bunny (default when the mesh is there), vase, box or plain
  std::filesystem::path bunny_ply;
  int width = 1280, height = 960;  // the virtual camera's resolution
};

class SimulatedScanner {
 public:
  // Starts the simulator; throws std::runtime_error saying why it cannot.
  SimulatedScanner(const profile::MachineProfile& profile, const SimScanOptions& options);
  ~SimulatedScanner();

  // The pty to open as the board's serial port.
  std::string port() const;
  // A network camera client of the virtual camera; it keeps the metadata of its last frame.
  std::unique_ptr<camera::Camera> camera();
  // groundtruth/object.ply: the object's mesh in the platter frame.
  void write_object_mesh(const std::filesystem::path& groundtruth_dir) const;
  // groundtruth/cameras/<stem>.json and masks/<stem>.png of the camera's last frame.
  void store_last_capture(const std::filesystem::path& groundtruth_dir, const std::string& stem) const;

 private:
  std::unique_ptr<sim::Simulator> simulator_;
  std::shared_ptr<std::map<std::string, std::string>> last_metadata_;
};

}  // namespace app
