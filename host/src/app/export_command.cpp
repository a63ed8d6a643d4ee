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
  const std::map<std::string, mesh::MeshFormat> formats = {{"stl", mesh::MeshFormat::kStl},
                                                           {"glb", mesh::MeshFormat::kGlb},
                                                           {"obj", mesh::MeshFormat::kObj},
                                                           {"ply", mesh::MeshFormat::kPly}};
  sub->add_option("--format", command->format, "stl, glb, obj or ply")
      ->required()
      ->transform(CLI::CheckedTransformer(formats, CLI::ignore_case));
  sub->add_option("-o,--out", command->out, "The file to write")->required();
  sub->callback(
      [command, exit_code] { *exit_code = pipeline::run_export(*command, std::cout, std::cerr); });
}

}  // namespace app
