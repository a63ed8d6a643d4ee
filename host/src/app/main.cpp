// scanhost: the turntable scanner's command-line host.
#include <CLI/CLI.hpp>

#include <iostream>
#include <string>

#include "app/board_command.h"
#include "app/export_command.h"
#include "app/number_flags.h"
#include "app/ports_command.h"
#include "app/reconstruct_command.h"
#include "app/report_command.h"
#include "app/scan_command.h"
#include "app/selfcheck.h"
#include "app/sim_command.h"

int main(int argc, char** argv) {
  CLI::App app{"scanhost: drive a turntable 3D scanner and reconstruct what it captured"};
  app.set_version_flag("--version", "scanhost " SCANHOST_VERSION);
  app.require_subcommand(1);
  int exit_code = 0;

  app.add_subcommand("selfcheck", "Report which parts and external tools are present")
      ->callback([&] { exit_code = app::print_selfcheck(app::run_selfcheck(), std::cout); });
  app::add_scan_command(app, &exit_code);
  app::add_sim_command(app, &exit_code);
  app::add_ports_command(app, &exit_code);
  app::add_board_command(app, &exit_code);
  app::add_reconstruct_command(app, &exit_code);
  app::add_calibrate_command(app, &exit_code);
  app::add_export_command(app, &exit_code);
  app::add_report_command(app, &exit_code);
  app::refuse_non_finite_numbers(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 prints help and --version as a "parse error" with code 0; every real one is a bad
    // command line, which exits 2 like every other command's bad flags (docs/exit-status.md).
    return app.exit(e) == 0 ? 0 : 2;
  }
  return exit_code;
}
