// `scanhost ports`: the serial ports with their USB identity, likely boards marked.
#pragma once

#include <CLI/CLI.hpp>

namespace app {

// Registers the subcommand; its outcome goes to *exit_code.
void add_ports_command(CLI::App& app, int* exit_code);

}  // namespace app
