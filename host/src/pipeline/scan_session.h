// `scanhost scan` as a job: the board and the camera (or the built-in simulator) driven through a
// capture into a resumable scan folder, then the reconstruction. The command line (app/) merges
// its flags with the config file into the job; tests replace the hardware through ScanParts.
#pragma once

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>

#include "camera/camera.h"
#include "capture/turntable.h"
#include "config/scan_config.h"
#include "profile/machine_profile.h"
#include "sim/simulator.h"

namespace pipeline {

// The parts a test replaces; empty members are built from the configuration.
struct ScanParts {
  std::unique_ptr<capture::Link> link;
  std::unique_ptr<camera::Camera> camera;
  int boot_timeout_ms = -1;              // -1: from the configuration
  std::function<bool()> stop_requested;  // default: Ctrl-C (SIGINT) or SIGTERM
};

struct ScanJob {
  config::ScanConfig config;                 // merged and validated
  profile::MachineProfile machine;           // config.profile, loaded
  std::filesystem::path out;                 // the folder to create; empty: a new dated one
  std::filesystem::path resume;              // the folder to continue instead
  std::optional<int> images_asked;           // an N given with resume: it must be the folder's
  std::optional<sim::SimOptions> simulator;  // scan the built-in simulator
  bool interactive = false;                  // `out` is a terminal: progress redrawn in place
};

// Runs the scan; returns the exit status: 0 done, 1 failed, 2 bad configuration, 130 interrupted.
int run_scan(const ScanJob& job, ScanParts parts, std::ostream& out, std::ostream& err);

}  // namespace pipeline
