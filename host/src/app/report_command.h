// `scanhost report`: its command line (CLI11); the run is pipeline::run_report.
#pragma once

namespace CLI {
class App;
}

namespace app {

// Add the subcommand to `app`; its callback sets *exit_code.
void add_report_command(CLI::App& app, int* exit_code);

}  // namespace app
