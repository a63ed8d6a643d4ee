// `scanhost reconstruct` and `scanhost calibrate`: their command lines (CLI11); the runs are
// pipeline::run_reconstruct and pipeline::run_calibrate.
#pragma once

namespace CLI {
class App;
}

namespace app {

// Add the subcommand to `app`; its callback sets *exit_code.
void add_reconstruct_command(CLI::App& app, int* exit_code);
void add_calibrate_command(CLI::App& app, int* exit_code);

}  // namespace app
