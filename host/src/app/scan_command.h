// `scanhost scan`: its command line, merged with the config file into a pipeline::ScanJob
// (pipeline/scan_session.h runs it).
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>

#include "app/sim_flags.h"
#include "config/scan_config.h"
#include "pipeline/scan_session.h"

namespace app {

// What the command line gave, before it is merged with the config file.
struct ScanRequest {
  std::string config_file;   // --config
  std::string out;           // --out; empty: a new dated folder
  std::string resume;        // --resume DIR
  bool sim = false;          // --sim
  SimulatorFlags sim_flags;  // --sim-*
  // Overrides of config keys, set only when their flag was given.
  std::optional<std::string> profile, port, direction, mode, camera, camera_address, camera_source,
      camera_folder, gpio_chip, camera_token;
  std::optional<int> images, baud, settle_ms, reshoots, gpio_line, pulse_ms, camera_timeout_ms;
  std::optional<double> start_deg, spin_rpm;
  bool home = false;
  bool active_low = false;
  bool keep_on_card = false;
  bool no_reconstruct = false;
};

using pipeline::ScanParts;

// Merges the config file and the flags and validates them. Throws config::ConfigError.
config::ScanConfig resolve_config(const ScanRequest& request);
// Runs the scan (pipeline::run_scan); returns the exit status: 0 done, 1 failed, 2 bad
// configuration, 130 interrupted.
int run_scan(const ScanRequest& request, ScanParts parts, std::ostream& out, std::ostream& err);
// Registers the subcommand; its outcome goes to *exit_code.
void add_scan_command(CLI::App& app, int* exit_code);

}  // namespace app
