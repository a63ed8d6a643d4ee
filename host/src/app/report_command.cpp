#include "app/report_command.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

#include "pipeline/report_stage.h"

namespace app {

void add_report_command(CLI::App& app, int* exit_code) {
  auto command = std::make_shared<pipeline::ReportCommand>();
  auto out = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand(
      "report", "Write report.html again from what a reconstruction left on disk");
  sub->add_option("dir", command->input, "Scan folder, or the plain folder of images")
      ->required()
      ->check(CLI::ExistingDirectory);
  sub->add_option("--out", *out,
                  "Where `reconstruct` wrote (its --out; default <scan>/reconstruction)");
  sub->add_option("--max-points", command->page.viewer.max_points,
                  "Points of the cloud the 3D view draws at most")
      ->check(CLI::Range(1, 50000000));
  sub->add_flag("!--no-mesh", command->page.viewer.mesh, "Leave the mesh out of the 3D view");
  sub->add_option("--shot-size", command->page.tile_size,
                  "Longest side of each shot's picture, pixels")
      ->check(CLI::Range(32, 4096));
  sub->callback([command, out, exit_code] {
    if (!out->empty()) command->out = *out;
    *exit_code = pipeline::run_report(*command, std::cout, std::cerr);
  });
}

}  // namespace app
