// The mesh files read back: every format by assimp with the counts and colours written, the STL
// by admesh (one part, closed, consistently oriented), the GLB by the Khronos glTF validator
// (npm gltf-validator, which scripts/test.sh installs under the build folder) with no error.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>

#include "mesh/mesh_export.h"
#include "mesh/poisson.h"
#include "mesh/texture_atlas.h"
#include "mesh/topology.h"
#include "mesh/vertex_colors.h"
#include "shapes.h"
#include "util/process.h"

namespace {

namespace fs = std::filesystem;

class MeshFiles : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    const cloud::PointCloud cloud = mesh_test::sphere_cloud(30, {0, 0, 30}, 8000);
    sphere_ =
        new cloud::TriangleMesh(mesh::largest_component(mesh::poisson_surface(cloud, {}).mesh));
    mesh::color_from_cloud(*sphere_, cloud);
    dir_ = new fs::path(fs::temp_directory_path() / ("mesh-files-" + std::to_string(::getpid())));
    fs::create_directories(*dir_);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete sphere_;
    delete dir_;
  }
  static cloud::TriangleMesh* sphere_;
  static fs::path* dir_;
};
cloud::TriangleMesh* MeshFiles::sphere_ = nullptr;
fs::path* MeshFiles::dir_ = nullptr;

// The output of `program args` and its exit status (-1: it did not start).
std::pair<int, std::string> run(const std::string& program, const std::vector<std::string>& args) {
  std::vector<std::string> argv = {program};
  argv.insert(argv.end(), args.begin(), args.end());
  const std::optional<util::ProcessResult> result = util::run_process(argv);
  return result ? std::pair{result->exit_code, result->output} : std::pair{-1, std::string()};
}

TEST_F(MeshFiles, EveryFormatReadsBackWithItsCountsAndColours) {
  ASSERT_TRUE(mesh::topology(*sphere_).watertight());
  for (const auto& [format, name] :
       {std::pair{mesh::MeshFormat::kStl, "m.stl"}, std::pair{mesh::MeshFormat::kGlb, "m.glb"},
        std::pair{mesh::MeshFormat::kObj, "m.obj"}, std::pair{mesh::MeshFormat::kPly, "m.ply"}}) {
    const fs::path path = *dir_ / name;
    mesh::write_mesh(*sphere_, format, path);
    const cloud::TriangleMesh back = mesh::read_mesh(path);
    EXPECT_EQ(back.triangles.size(), sphere_->triangles.size()) << name;
    EXPECT_EQ(back.vertices.size(), sphere_->vertices.size()) << name;
    const mesh::Topology t = mesh::topology(back);
    EXPECT_TRUE(t.watertight()) << name;
    EXPECT_NEAR(t.volume, mesh::topology(*sphere_).volume, 1e-3 * t.volume) << name;
    if (format == mesh::MeshFormat::kGlb || format == mesh::MeshFormat::kPly) {
      ASSERT_EQ(back.colors.size(), back.vertices.size()) << name << " has its colours";
    }
  }
  EXPECT_TRUE(fs::is_regular_file(*dir_ / "m.mtl")) << "the OBJ's material file";
  EXPECT_THROW(mesh::write_mesh({}, mesh::MeshFormat::kStl, *dir_ / "empty.stl"),
               std::runtime_error);
  EXPECT_THROW(mesh::write_mesh(*sphere_, mesh::MeshFormat::kStl, *dir_ / "no" / "such.stl"),
               std::runtime_error);
  EXPECT_THROW(mesh::read_mesh(*dir_ / "missing.ply"), std::runtime_error);
}

// glTF counts in metres: a sphere of 30 mm radius is 0.03 across its half in the file.
TEST_F(MeshFiles, GlbIsInMetresAndReadsBackInMillimetres) {
  const fs::path path = *dir_ / "metres.glb";
  mesh::write_mesh(*sphere_, mesh::MeshFormat::kGlb, path);
  const cloud::TriangleMesh raw = mesh::read_mesh(path, 1.0);
  const cloud::TriangleMesh mm = mesh::read_mesh(path);
  float top = 0, top_mm = 0;
  for (const Eigen::Vector3f& v : raw.vertices) top = std::max(top, v.z());
  for (const Eigen::Vector3f& v : mm.vertices) top_mm = std::max(top_mm, v.z());
  EXPECT_NEAR(top, 0.060f, 0.001f);
  EXPECT_NEAR(top_mm, 60.0f, 1.0f);
}

TEST_F(MeshFiles, AdmeshFindsTheStlClosedAndInOnePart) {
  if (!util::find_program("admesh")) GTEST_SKIP() << "admesh is not installed";
  const fs::path path = *dir_ / "admesh.stl";
  mesh::write_mesh(*sphere_, mesh::MeshFormat::kStl, path);
  const auto [status, out] = run("admesh", {path.string()});
  ASSERT_EQ(status, 0) << out;
  for (const char* want : {"Number of parts +: +1 ", "Backwards edges +: +0",
                           "Degenerate facets +: +0", "Edges fixed +: +0", "Facets added +: +0"}) {
    EXPECT_TRUE(std::regex_search(out, std::regex(want))) << want << "\n" << out;
  }
}

TEST_F(MeshFiles, TheKhronosValidatorFindsNoErrorInTheGlb) {
  const fs::path validator = SCANNER_GLTF_VALIDATOR;
  if (!fs::is_regular_file(validator / "index.js")) {
    GTEST_SKIP() << "the glTF validator is missing: " << validator
                 << " (scripts/test.sh installs npm's gltf-validator there)";
  }
  if (!util::find_program("node")) GTEST_SKIP() << "node is not installed";
  const fs::path path = *dir_ / "valid.glb";
  mesh::write_mesh(*sphere_, mesh::MeshFormat::kGlb, path);
  const auto [status, out] = run("node", {SCANNER_GLB_SCRIPT, validator.string(), path.string()});
  EXPECT_EQ(status, 0) << out;
  EXPECT_NE(out.find("errors 0"), std::string::npos) << out;
  EXPECT_NE(out.find("vertex colours true"), std::string::npos) << out;
}

// The floats of the accessor of `attribute` in a GLB's first primitive, read from its chunks.
std::vector<float> glb_floats(const fs::path& path, const std::string& attribute,
                              nlohmann::json* doc) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  uint32_t json_length = 0;
  std::memcpy(&json_length, bytes.data() + 12, 4);
  *doc = nlohmann::json::parse(bytes.substr(20, json_length));
  const size_t bin = 20 + json_length + 8;  // the BIN chunk's data, after its header
  const nlohmann::json& accessor =
      (*doc)["accessors"][(*doc)["meshes"][0]["primitives"][0]["attributes"][attribute].get<int>()];
  const nlohmann::json& view = (*doc)["bufferViews"][accessor["bufferView"].get<int>()];
  const size_t offset = bin + view.value("byteOffset", 0) + accessor.value("byteOffset", 0);
  const size_t count = accessor["count"].get<size_t>() * (accessor["type"] == "VEC2" ? 2 : 3);
  std::vector<float> values(count);
  std::memcpy(values.data(), bytes.data() + offset, count * sizeof(float));
  return values;
}

// Where the GLB's scene node sends the platter's axis (+z): its matrix is column-major.
Eigen::Vector3d up_in_gltf(const nlohmann::json& doc) {
  const nlohmann::json& node = doc["nodes"][doc["scenes"][0]["nodes"][0].get<int>()];
  if (!node.contains("matrix")) return Eigen::Vector3d::UnitZ();
  return {node["matrix"][8].get<double>(), node["matrix"][9].get<double>(),
          node["matrix"][10].get<double>()};
}

TEST_F(MeshFiles, GlbStandsOnGltfsUpWithItsVerticesInThePlatterFrame) {
  const fs::path path = *dir_ / "up.glb";
  mesh::write_mesh(*sphere_, mesh::MeshFormat::kGlb, path);
  nlohmann::json doc;
  const std::vector<float> positions = glb_floats(path, "POSITION", &doc);
  EXPECT_TRUE(up_in_gltf(doc).isApprox(Eigen::Vector3d::UnitY())) << up_in_gltf(doc).transpose();
  // The vertices themselves are as written (metres, z up): the sphere's top is at 60 mm in z.
  float top = -1;
  for (size_t i = 2; i < positions.size(); i += 3) top = std::max(top, positions[i]);
  EXPECT_NEAR(top, 0.060, 0.002);
}

TEST_F(MeshFiles, ATexturedGlbEmbedsItsAtlasWithTheCornersWhereTheyWere) {
  mesh::ColorView view;  // from +z, 200 mm away, the sphere's top in a 200 x 200 image
  view.projection << 400, 0, -100, 100 * 200 + 100 * 60, 0, -400, -100, 100 * 200 + 100 * 60, 0, 0,
      -1, 260;
  view.image = cv::Mat(200, 200, CV_8UC3);
  cv::randu(view.image, 0, 255);
  const mesh::TexturedMesh textured = mesh::texture_atlas(*sphere_, {view});
  ASSERT_GT(textured.faces_from_views, 0u);
  const fs::path path = *dir_ / "textured.glb";
  mesh::write_textured_glb(textured, path);
  nlohmann::json doc;
  const std::vector<float> uv = glb_floats(path, "TEXCOORD_0", &doc);
  ASSERT_EQ(uv.size(), 2 * textured.uv.size());
  // glTF's texture coordinates count from the image's top left, as the atlas's do.
  for (size_t i = 0; i < textured.uv.size(); i += 97) {
    EXPECT_NEAR(uv[2 * i], textured.uv[i].x(), 1e-6) << i;
    EXPECT_NEAR(uv[2 * i + 1], textured.uv[i].y(), 1e-6) << i;
  }
  ASSERT_EQ(doc["images"].size(), 1u) << doc.dump();
  EXPECT_EQ(doc["images"][0]["mimeType"], "image/jpeg");
  EXPECT_TRUE(doc["images"][0].contains("bufferView")) << "the atlas is not embedded";
  EXPECT_TRUE(doc["materials"][0]["pbrMetallicRoughness"].contains("baseColorTexture"));
  EXPECT_FALSE(doc["meshes"][0]["primitives"][0]["attributes"].contains("COLOR_0"));
  EXPECT_TRUE(up_in_gltf(doc).isApprox(Eigen::Vector3d::UnitY()));
  const mesh::Topology back = mesh::topology(mesh::welded(mesh::read_mesh(path)));
  EXPECT_EQ(back.triangles, sphere_->triangles.size());
  EXPECT_TRUE(back.watertight());

  const fs::path validator = SCANNER_GLTF_VALIDATOR;
  if (!fs::is_regular_file(validator / "index.js") || !util::find_program("node")) {
    GTEST_SKIP() << "the glTF validator or node is missing: " << validator;
  }
  const auto [status, out] = run("node", {SCANNER_GLB_SCRIPT, validator.string(), path.string()});
  EXPECT_EQ(status, 0) << out;
  EXPECT_NE(out.find("errors 0"), std::string::npos) << out;
}

}  // namespace
