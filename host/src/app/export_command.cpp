#include "app/export_command.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <map>
#include <memory>

#include "pipeline/export.h"

namespace app {

void add_export_command(CLI::App& app, int* exit_code) {
  auto command = std::make_shared<pipeline::ExportCommand>();
  CLI::App* sub =
      app.add_subcommand("export", "Write a reconstruction's mesh again as STL, GLB, OBJ or PLY");
  sub->add_option("scan", command->input, "Scan folder (or its reconstruction folder)")
      ->required()
      ->check(CLI::ExistingDirectory);
  auto format = std::make_shared<std::string>();
  sub->add_option("--format", *format, "stl, glb, obj or ply")
      ->required()
      ->check(CLI::IsMember({"stl", "glb", "obj", "ply"}));
  sub->add_option("-o,--out", command->out, "The file to write")->required();
  sub->callback(
      [command, exit_code] { *exit_code = pipeline::run_export(*command, std::cout, std::cerr); });
}

}  // namespace app
