// scanhost: the turntable scanner's command-line host.
#include <CLI/CLI.hpp>

#include <iostream>
#include <string>

#include "app/board_command.h"
#include "app/ports_command.h"
#include "app/scan_command.h"
#include "app/selfcheck.h"
#include "sfm/commands.h"

namespace {

// A subcommand whose issue has not landed: says so and fails, never pretends.
void add_pending(CLI::App& app, const std::string& name, const std::string& description, int* exit_code) {
  CLI::App* sub = app.add_subcommand(name, description + " (not implemented yet)");
  sub->allow_extras();
  sub->callback([name, exit_code] {
    std::cerr << "scanhost " << name << ": not implemented yet in this version\n";
    *exit_code = 3;
  });
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"scanhost: drive a turntable 3D scanner and reconstruct what it captured"};
  app.set_version_flag("--version", "scanhost " SCANHOST_VERSION);
  app.require_subcommand(1);
  int exit_code = 0;

  app.add_subcommand("selfcheck", "Report which parts and external tools are present")->callback([&] {
    exit_code = app::print_selfcheck(app::run_selfcheck(), std::cout);
  });
  app::add_scan_command(app, &exit_code);
  add_pending(app, "sim", "Run the virtual turntable and camera behind a pseudo-terminal", &exit_code);
  app::add_ports_command(app, &exit_code);
  app::add_board_command(app, &exit_code);
  sfm::add_reconstruct_command(app, &exit_code);
  sfm::add_calibrate_command(app, &exit_code);

  CLI11_PARSE(app, argc, argv);
  return exit_code;
}
