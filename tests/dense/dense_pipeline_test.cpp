// The whole dense stage (pipeline::run_dense) on templeSparseRing posed from its true cameras, and
// its errors on bad input: no sparse model, colmap missing or failing.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>

#include "cloud/ply.h"
#include "colmap/model.h"
#include "mvs/dense_stereo.h"
#include "pipeline/dense_stage.h"
#include "pipeline/mesh_stage.h"
#include "pipeline/metrics_json.h"
#include "sfm/masks.h"
#include "sfm/reference_poses.h"
#include "util/process.h"

namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("dense_" + std::to_string(::getpid()) + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// <workspace>/sparse from Middlebury's true poses: one PINHOLE camera per view, no points.
void write_true_model(const fs::path& par, const fs::path& workspace) {
  colmap::Model model;
  uint32_t id = 1;
  for (const sfm::ReferenceView& view : sfm::read_reference_views(par)) {
    colmap::Camera camera;
    camera.id = id;
    camera.width = 640;
    camera.height = 480;
    // Middlebury's pixel centres are integers, COLMAP's half-integers.
    camera.params = {view.k(0, 0), view.k(1, 1), view.k(0, 2) + 0.5, view.k(1, 2) + 0.5};
    model.cameras[id] = camera;
    colmap::Image image;
    image.id = image.camera_id = id;
    image.name = view.name;
    image.rotation = Eigen::Quaterniond(view.pose.rotation);
    image.translation = view.pose.translation;
    model.images[id++] = image;
  }
  colmap::write_text_model(model, workspace / "sparse-text");
  fs::create_directories(workspace / "sparse");
  const auto run = util::run_process({"colmap", "model_converter", "--input_path",
                                      (workspace / "sparse-text").string(), "--output_path",
                                      (workspace / "sparse").string(), "--output_type", "BIN"});
  ASSERT_TRUE(run && run->exit_code == 0);
}

// The dense stage on templeSparseRing posed from templeSR_par.txt into `ws`, small and quick for
// the test (the scanner's default is 640 px, 4 sources, 5 sweeps). With `masks`, object masks as
// the SfM stage makes them (sfm::object_mask), against the data set's black backdrop as the
// empty-platter photo: grey-level threshold 50, so that the dark grey support behind the temple's
// base is background, and no growing, so that the silhouette does not bleed.
pipeline::DenseResult run_temple(const fs::path& ws, bool masks) {
  const fs::path data = fs::path(SCANNER_DATA_DIR) / "middlebury" / "templeSparseRing";
  write_true_model(data / "templeSR_par.txt", ws);
  if (masks) {
    sfm::MaskOptions mask_options;
    mask_options.threshold = 50;
    mask_options.grow_fraction = 0;
    fs::create_directories(ws / "masks");
    for (const sfm::ReferenceView& view : sfm::read_reference_views(data / "templeSR_par.txt")) {
      const cv::Mat image = cv::imread((data / view.name).string());
      const cv::Mat black = cv::Mat::zeros(image.size(), image.type());
      EXPECT_TRUE(cv::imwrite((ws / "masks" / (view.name + ".png")).string(),
                              sfm::object_mask(image, black, mask_options)));
    }
  }
  pipeline::DenseOptions options;
  options.stereo.workspace = ws;
  options.stereo.image_dir = data;
  options.stereo.max_image_size = 240;
  options.stereo.mvs.selection.max_sources = 2;
  options.stereo.mvs.patch_match.iterations = 3;
  options.stereo.fusion_min_pixels = 3;
  options.stereo.colmap_cuda = false;
  return pipeline::run_dense(options, nullptr);
}

// Share of `cloud` inside the bounding box in the data set's README.txt.
double share_in_true_box(const cloud::PointCloud& cloud) {
  const Eigen::Vector3f low(-0.073568f, 0.021728f, -0.012445f),
      high(0.028855f, 0.181892f, 0.062736f);
  size_t inside = 0;
  for (const auto& p : cloud.points) {
    inside += (p.array() >= low.array()).all() && (p.array() <= high.array()).all();
  }
  return double(inside) / double(std::max<size_t>(cloud.size(), 1));
}

// Skips the calling test without the data set or colmap.
#define TEMPLE_REQUIREMENTS()                                                         \
  do {                                                                                \
    const fs::path par =                                                              \
        fs::path(SCANNER_DATA_DIR) / "middlebury/templeSparseRing/templeSR_par.txt";  \
    if (!fs::exists(par)) GTEST_SKIP() << "reference data missing: " << par.string(); \
    if (!util::find_program("colmap")) GTEST_SKIP() << "colmap is not installed";     \
  } while (0)

// The whole stage end to end without masks: cloud.ply with normals and the right colours, the
// cleanup steps, metrics.json, then the mesh stage. Without masks the support behind the temple's
// base, a real surface the views agree on and joined to the temple where they touch, stays in
// the cloud (no fusion bound or DBSCAN eps separates it): 90.9 % inside the true box, measured.
TEST(DenseStage, TempleSparseRingGivesAColouredCloudMeshAndMetrics) {
  TEMPLE_REQUIREMENTS();
  const fs::path ws = temp_dir("temple");
  const pipeline::DenseResult result = run_temple(ws, false);
  EXPECT_EQ(result.engine, "cpu-patchmatch");
  EXPECT_EQ(result.mvs.views, 16u);
  const cloud::PointCloud cloud = cloud::read_ply_cloud(ws / "cloud.ply");
  ASSERT_TRUE(cloud.has_normals() && cloud.has_colors());
  ASSERT_GT(cloud.size(), 2000u);
  // The plaster is light on a black backdrop: colours taken from the right pixels are light.
  double grey = 0;
  for (const cloud::Color& c : cloud.colors) grey += (c[0] + c[1] + c[2]) / 3.0;
  EXPECT_GT(grey / double(cloud.size()), 60.0);
  EXPECT_GE(share_in_true_box(cloud), 0.85);  // a bound against getting worse
  ASSERT_EQ(result.clean.steps.size(), 2u);
  EXPECT_EQ(result.clean.steps[0].before, result.fused_points);
  pipeline::write_metrics_json({{}, result, {}, {}, {}}, ws / "metrics.json");
  std::ifstream in(ws / "metrics.json");
  const nlohmann::json metrics = nlohmann::json::parse(in);
  EXPECT_EQ(metrics["dense"]["cleanup"][1]["points_after"], cloud.size());
  EXPECT_GE(metrics["dense"]["stages"].size(), 5u);

  // The mesh stage on it: no platter here, so in the model's units, closed by Poisson itself.
  const pipeline::MeshResult mesh = pipeline::run_mesh_stage(result, ws, {});
  EXPECT_EQ(mesh.units, "model units");
  EXPECT_EQ(mesh.bottom_points, 0u);
  EXPECT_TRUE(mesh.topology.watertight()) << mesh.topology.open_edges << " open edges, "
                                          << mesh.topology.non_manifold_edges << " non-manifold";
  EXPECT_EQ(mesh.topology.components, 1u);
  for (const fs::path& file : {mesh.stl, mesh.glb, mesh.obj, mesh.ply}) {
    EXPECT_GT(fs::file_size(file), 1000u) << file;
  }
  fs::remove_all(ws);
}

// The criterion, with masks as the scanner has them: 99.13-99.15 % measured over three
// runs (98.9 % with the masks grown by 1 % of the diagonal, 98.8 % at threshold 40).
TEST(DenseStage, TempleSparseRingCloudLiesInsideTheTrueBoundingBox) {
  TEMPLE_REQUIREMENTS();
  const fs::path ws = temp_dir("temple-box");
  const pipeline::DenseResult result = run_temple(ws, true);
  const cloud::PointCloud cloud = cloud::read_ply_cloud(ws / "cloud.ply");
  ASSERT_GT(cloud.size(), 2000u);
  EXPECT_GE(share_in_true_box(cloud), 0.99) << cloud.size() << " points";
  fs::remove_all(ws);
}

// A COLMAP built with CUDA (a wrapper round the real one that says so in `-h` and whose
// patch_match_stereo fails as a missing GPU would) gets its own patch_match_stereo on the
// undistorted workspace, with the geometric-consistency pass, and its failure names the stage.
TEST(DenseStage, ColmapWithCudaRunsItsOwnPatchMatchStereo) {
  TEMPLE_REQUIREMENTS();
  const fs::path ws = temp_dir("cuda");
  const fs::path data = fs::path(SCANNER_DATA_DIR) / "middlebury" / "templeSparseRing";
  write_true_model(data / "templeSR_par.txt", ws);
  const fs::path wrapper = ws / "colmap-cuda", calls = ws / "calls.txt";
  std::ofstream(wrapper)
      << "#!/bin/sh\n"
         "if [ \"$1\" = -h ]; then echo 'COLMAP 3.8 (Commit 0 with CUDA)'; exit 0; fi\n"
         "echo \"$@\" >> "
      << calls.string()
      << "\n"
         "if [ \"$1\" = patch_match_stereo ]; then echo 'no CUDA device'; exit 1; fi\n"
         "exec colmap \"$@\"\n";
  fs::permissions(wrapper, fs::perms::owner_all);
  EXPECT_TRUE(mvs::colmap_has_cuda(wrapper.string()));
  EXPECT_FALSE(mvs::colmap_has_cuda("colmap")) << "Debian's COLMAP 3.8 is built without CUDA";
  pipeline::DenseOptions options;
  options.stereo.workspace = ws;
  options.stereo.image_dir = data;
  options.stereo.max_image_size = 240;
  options.stereo.colmap = wrapper.string();
  try {
    pipeline::run_dense(options, nullptr);
    FAIL() << "the failing patch_match_stereo was not reported";
  } catch (const colmap::ColmapError& e) {
    EXPECT_NE(std::string(e.what()).find("patch_match_stereo"), std::string::npos) << e.what();
  }
  std::ifstream in(calls);
  std::string line, pmvs;
  while (std::getline(in, line)) {
    if (line.rfind("patch_match_stereo", 0) == 0) pmvs = line;
  }
  EXPECT_NE(pmvs.find("--workspace_path " + (ws / "dense").string()), std::string::npos) << pmvs;
  EXPECT_NE(pmvs.find("--PatchMatchStereo.geom_consistency true"), std::string::npos) << pmvs;
  EXPECT_FALSE(
      fs::exists(ws / "dense" / "stereo" / "depth_maps" / "templeSR0001.png.geometric.bin"))
      << "the CPU PatchMatch ran as well";
  fs::remove_all(ws);
}

TEST(DenseStage, BadInputsGiveClearErrors) {
  const fs::path ws = temp_dir("bad");
  pipeline::DenseOptions options;
  options.stereo.workspace = ws;
  options.stereo.image_dir = ws;
  try {
    pipeline::run_dense(options, nullptr);
    FAIL() << "no sparse model accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no sparse model"), std::string::npos) << e.what();
  }
  // A model, but colmap missing or failing.
  colmap::Model model;
  colmap::Camera camera;
  camera.id = 1;
  camera.width = camera.height = 10;
  camera.params = {10, 10, 5, 5};
  model.cameras[1] = camera;
  fs::create_directories(ws / "sparse");
  for (const char* name : {"cameras.bin", "images.bin", "points3D.bin"}) {
    std::ofstream(ws / "sparse" / name, std::ios::binary).write("\0\0\0\0\0\0\0\0", 8);
  }
  options.stereo.colmap = "no-such-colmap-program";
  EXPECT_THROW(pipeline::run_dense(options, nullptr), colmap::ColmapError);
  options.stereo.colmap = "false";  // exits 1 at every stage
  try {
    pipeline::run_dense(options, nullptr);
    FAIL() << "a failing colmap accepted";
  } catch (const colmap::ColmapError& e) {
    EXPECT_NE(std::string(e.what()).find("image_undistorter"), std::string::npos) << e.what();
  }
  fs::remove_all(ws);
}

// --dense-size 0 ("as captured") is image_undistorter's -1: its 0 fails a check and aborts.
TEST(DenseStage, DenseSizeZeroAsksTheUndistorterForNoLimit) {
  const fs::path ws = temp_dir("full-size");
  fs::create_directories(ws / "sparse");
  for (const char* name : {"cameras.bin", "images.bin", "points3D.bin"}) {
    std::ofstream(ws / "sparse" / name, std::ios::binary).write("\0\0\0\0\0\0\0\0", 8);
  }
  const fs::path wrapper = ws / "colmap-records", calls = ws / "calls.txt";
  std::ofstream(wrapper) << "#!/bin/sh\necho \"$@\" >> " << calls.string() << "\nexit 1\n";
  fs::permissions(wrapper, fs::perms::owner_all);
  pipeline::DenseOptions options;
  options.stereo.workspace = ws;
  options.stereo.image_dir = ws;
  options.stereo.max_image_size = 0;
  options.stereo.colmap = wrapper.string();
  EXPECT_THROW(pipeline::run_dense(options, nullptr), colmap::ColmapError);
  std::ifstream in(calls);
  std::string call;
  std::getline(in, call);
  EXPECT_NE(call.find("image_undistorter"), std::string::npos) << call;
  EXPECT_NE(call.find("--max_image_size -1"), std::string::npos) << call;
  fs::remove_all(ws);
}

}  // namespace
