// `scanhost reconstruct`, dense part: from the sparse model in <workspace>/sparse to the cleaned,
// coloured cloud <workspace>/cloud.ply. Stages: colmap image_undistorter (images and masks) into
// <workspace>/dense; depth and normal maps by COLMAP's patch_match_stereo when it was built with
// CUDA, else by the project's CPU PatchMatch (mvs::run_mvs); colmap stereo_fusion; the platter cut
// (optional); DBSCAN, SOR and radius cleanup (cloud::clean); optionally colmap poisson_mesher to
// <workspace>/mesh.ply.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cloud/clean.h"
#include "cloud/platter.h"
#include "mvs/mvs.h"
#include "sfm/colmap_runner.h"

namespace mvs {

struct DenseOptions {
  std::filesystem::path workspace;  // holds sparse/ and, when masks were made, masks/
  std::filesystem::path image_dir;  // the images the sparse model names
  int max_image_size = 640;         // longest side of the dense images (0: as captured)
  MvsOptions mvs;
  // Cut the turntable's platter (cloud/platter.h) before the cleanup; the axis and the cameras'
  // side come from the sparse model's camera ring. Off for data sets shot without a platter.
  bool remove_platter = false;
  cloud::PlatterOptions platter;
  cloud::CleanOptions clean;
  int fusion_min_pixels = 5;       // stereo_fusion's min_num_pixels (COLMAP's default)
  bool mesh = false;
  std::optional<int> mesh_trim;     // poisson_mesher's trim; default from the cloud's size
  std::optional<bool> colmap_cuda;  // default: ask `colmap -h`
  std::string colmap = "colmap";
  int threads = 2;
};

struct DenseResult {
  std::string engine;  // "cpu-patchmatch" or "colmap-patch_match_stereo"
  MvsSummary mvs;      // CPU engine only
  size_t fused_points = 0;
  cloud::CleanReport clean;
  std::vector<sfm::StageTiming> stages;  // every stage, COLMAP's and the project's
  std::filesystem::path cloud;           // <workspace>/cloud.ply
  std::optional<std::filesystem::path> mesh;
  double seconds = 0;
};

// Runs the dense stage. Throws sfm::ColmapError (a COLMAP stage failed or colmap is missing) or
// std::runtime_error (no sparse model, empty cloud, ...) with a message for the user.
DenseResult run_dense(const DenseOptions& options, const Progress& progress);

// Adds a "dense" object to the metrics.json at `path` (created when missing): engine, points
// before and after each cleanup step, time per stage.
void add_dense_metrics(const DenseResult& result, const std::filesystem::path& path);

// poisson_mesher's trim for a cloud of `points` points: its default (10) empties small clouds.
int poisson_trim_for(size_t points);

// True when `colmap -h` reports a CUDA build.
bool colmap_has_cuda(const std::string& colmap);

}  // namespace mvs
