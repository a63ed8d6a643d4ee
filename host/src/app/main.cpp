// scanhost: the turntable scanner's command-line host.
#include <CLI/CLI.hpp>

#include <iostream>
#include <string>

#include "app/board_command.h"
#include "app/ports_command.h"
#include "app/reconstruct_command.h"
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

  CLI11_PARSE(app, argc, argv);
  return exit_code;
}
