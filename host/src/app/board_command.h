// `scanhost board`: the board by hand — info, status, home, move DEG, spin RPM, stop,
// config get [KEY], config set KEY VALUE.
#pragma once

#include <CLI/CLI.hpp>

#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "capture/turntable.h"

namespace app {

struct BoardRequest {
  std::string port = "auto";
  int baud = 115200;
  int boot_timeout_ms = 3000;
  std::vector<std::string> action;  // e.g. {"move", "90"}, {"config", "set", "settle_ms", "300"}
};

// Runs one action; returns the exit status: 0 done, 1 failed, 2 bad usage. A test passes `link`.
int run_board(const BoardRequest& request, std::unique_ptr<capture::Link> link, std::ostream& out,
              std::ostream& err);
// Registers the subcommand; its outcome goes to *exit_code.
void add_board_command(CLI::App& app, int* exit_code);

}  // namespace app
