// `scanhost sim`: the virtual turntable behind a pseudo-terminal, with its fault flags.
#pragma once

#include <CLI/CLI.hpp>

namespace app {

// Adds the `sim` subcommand to `app`; its exit status goes to *exit_code.
void add_sim_command(CLI::App& app, int* exit_code);

}  // namespace app
