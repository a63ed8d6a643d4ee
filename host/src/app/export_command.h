// `scanhost export`: its command line (CLI11); the run is pipeline::run_export.
#pragma once

namespace CLI {
class App;
}

namespace app {

// Add the subcommand to `app`; its callback sets *exit_code.
void add_export_command(CLI::App& app, int* exit_code);

}  // namespace app
