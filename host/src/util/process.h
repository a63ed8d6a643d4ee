// Runs external programs (colmap, avr-gcc, ...) from an argument vector, never through a shell.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace util {

struct ProcessResult {
  int exit_code = -1;  // the program's exit status, or 128 + signal number
  std::string output;  // stdout and stderr together
};

// Runs argv[0] (looked up in PATH) and waits for it. Returns nullopt when it cannot start.
// A stop request (util/stop_signal.h) ends the program (SIGTERM, then SIGKILL after 5 s) and
// throws util::Interrupted.
std::optional<ProcessResult> run_process(const std::vector<std::string>& argv);

// Full path of an executable found in PATH, or nullopt.
std::optional<std::string> find_program(const std::string& name);

}  // namespace util
