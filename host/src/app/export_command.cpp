#include "app/export_command.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <map>
#include <memory>
#include <string>

#include "pipeline/export.h"

namespace app {

void add_export_command(CLI::App& app, int* exit_code) {
  auto command = std::make_shared<pipeline::ExportCommand>();
  CLI::App* sub =
      app.add_subcommand("export", "Write a reconstruction's mesh again as STL, GLB, OBJ or PLY");
  sub->add_option("scan", command->input, "Scan folder (or its reconstruction folder)")
      ->required()
      ->check(CLI::ExistingDirectory);
  // The name is checked as a name (the error lists the four); the callback maps it.
  auto format = std::make_shared<std::string>();
  sub->add_option("--format", *format, "stl, glb, obj or ply")
      ->required()
      ->check(CLI::IsMember({"stl", "glb", "obj", "ply"}));
  sub->add_option("-o,--out", command->out, "The file to write")->required();
  sub->callback([command, format, exit_code] {
    static const std::map<std::string, mesh::MeshFormat> formats = {
        {"stl", mesh::MeshFormat::kStl},
        {"glb", mesh::MeshFormat::kGlb},
        {"obj", mesh::MeshFormat::kObj},
        {"ply", mesh::MeshFormat::kPly}};
    command->format = formats.at(*format);
    *exit_code = pipeline::run_export(*command, std::cout, std::cerr);
  });
}

}  // namespace app
