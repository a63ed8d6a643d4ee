// `scanhost export` through its command line: each --format name writes that format (read back
// by its magic bytes and by assimp), from a workspace holding the reconstruction's mesh.ply.
#include <gtest/gtest.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>

#include "app/export_command.h"
#include "mesh/mesh_export.h"
#include "mesh/poisson.h"
#include "mesh/topology.h"
#include "shapes.h"

namespace {

namespace fs = std::filesystem;

std::string first_bytes(const fs::path& path, size_t count) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes(count, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(count));
  bytes.resize(static_cast<size_t>(in.gcount()));
  return bytes;
}

int run_export(const std::vector<std::string>& args) {
  CLI::App app("scanhost");
  app.require_subcommand(1);
  int exit_code = -1;
  app::add_export_command(app, &exit_code);
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  reversed.push_back("export");
  app.parse(reversed);
  return exit_code;
}

TEST(ExportCommand, EachFormatNameWritesThatFormat) {
  const fs::path dir = fs::temp_directory_path() / ("export-command-" + std::to_string(::getpid()));
  fs::create_directories(dir / "reconstruction");
  const cloud::TriangleMesh box = mesh::largest_component(
      mesh::poisson_surface(mesh_test::box_cloud({40, 30, 20}, 1.5f, true), {}).mesh);
  mesh::write_mesh(box, mesh::MeshFormat::kPly, dir / "reconstruction" / "mesh.ply");

  struct Case {
    std::string name, magic;
  };
  for (const Case& c :
       {Case{"stl", ""}, Case{"glb", "glTF"}, Case{"obj", ""}, Case{"ply", "ply\n"}}) {
    const fs::path out = dir / ("out." + c.name);
    ASSERT_EQ(run_export({dir.string(), "--format", c.name, "--out", out.string()}), 0) << c.name;
    if (!c.magic.empty()) {
      EXPECT_EQ(first_bytes(out, c.magic.size()), c.magic) << c.name;
    }
    const cloud::TriangleMesh back = mesh::read_mesh(out);
    EXPECT_GT(back.triangles.size(), 0u) << c.name;
    EXPECT_NEAR(mesh::topology(back).volume, mesh::topology(box).volume,
                0.01 * mesh::topology(box).volume)
        << c.name << " is in millimetres";
  }
  // A binary STL: an 80-byte header, then the triangle count, then 50 bytes a triangle.
  const uint64_t stl_bytes = fs::file_size(dir / "out.stl");
  EXPECT_EQ((stl_bytes - 84) % 50, 0u);
  EXPECT_NE(first_bytes(dir / "out.stl", 5), "solid") << "binary, not ASCII";
  EXPECT_TRUE(fs::is_regular_file(dir / "out.mtl")) << "the OBJ's material beside it";
  fs::remove_all(dir);
}

TEST(ExportCommand, AnUnknownFormatIsRefusedByName) {
  try {
    run_export({".", "--format", "png", "--out", "x.png"});
    FAIL() << "png was accepted";
  } catch (const CLI::ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("png not in {stl,glb,obj,ply}"), std::string::npos)
        << e.what();
  }
}

}  // namespace
