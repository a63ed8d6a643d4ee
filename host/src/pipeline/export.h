// `scanhost export`: one mesh file again, from a reconstruction's print mesh (mesh.ply), in the
// format asked for. A GLB is simplified for the web as the reconstruction's own is.
#pragma once

#include <filesystem>
#include <iosfwd>

#include "mesh/mesh_export.h"

namespace pipeline {

struct ExportCommand {
  std::filesystem::path input;  // a scan folder, or a reconstruction's workspace
  mesh::MeshFormat format = mesh::MeshFormat::kStl;
  std::filesystem::path out;
  size_t web_triangles = 200000;
};

// The process exit status: 0 written, 1 failed (the reason on `err`).
int run_export(const ExportCommand& command, std::ostream& out, std::ostream& err);

}  // namespace pipeline
