#include "pipeline/export.h"

#include <fmt/format.h>

#include <ostream>

#include "mesh/simplify.h"
#include "util/json_input.h"
#include "util/text_file.h"

namespace pipeline {
namespace fs = std::filesystem;

namespace {

// The workspace that holds the mesh: the folder itself or its reconstruction/.
fs::path mesh_workspace(const fs::path& input) {
  for (const fs::path& dir : {input, input / "reconstruction"}) {
    if (fs::is_regular_file(dir / "mesh.ply")) return dir;
  }
  throw std::runtime_error(input.string() +
                           " holds no mesh.ply (nor reconstruction/mesh.ply): run scanhost "
                           "reconstruct first, without --no-mesh");
}

// The mesh's units from metrics.json: millimetres unless it says model units.
bool in_millimetres(const fs::path& workspace) {
  const fs::path metrics = workspace / "metrics.json";
  if (!fs::is_regular_file(metrics)) return true;
  try {
    const nlohmann::json doc = util::parse_json(util::read_text(metrics), util::kMaxTextBytes);
    const nlohmann::json* mesh = doc.is_object() && doc.contains("mesh") ? &doc["mesh"] : nullptr;
    return !mesh || !mesh->is_object() || !mesh->contains("units") ||
           (*mesh)["units"] != "model units";
  } catch (const util::JsonInputError& e) {
    throw std::runtime_error(metrics.string() + ": " + e.what());
  }
}

}  // namespace

int run_export(const ExportCommand& command, std::ostream& out, std::ostream& err) {
  try {
    const fs::path workspace = mesh_workspace(command.input);
    cloud::TriangleMesh print = mesh::read_mesh(workspace / "mesh.ply");
    const bool mm = in_millimetres(workspace);
    if (command.format == mesh::MeshFormat::kGlb) {
      print = mesh::simplified(print, command.web_triangles);
    }
    mesh::write_mesh(print, command.format, command.out, mm ? 0.001 : 1.0);
    out << fmt::format("{}: {} triangles, {}\n", command.out.string(), print.triangles.size(),
                       mm ? "millimetres" : "model units");
    return 0;
  } catch (const std::exception& e) {
    err << "scanhost export: " << e.what() << '\n';
    return 1;
  }
}

}  // namespace pipeline
