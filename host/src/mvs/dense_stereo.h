// Dense stereo on a sparse model: colmap image_undistorter (images and masks) into
// <workspace>/dense; depth and normal maps by COLMAP's patch_match_stereo when it was built with
// CUDA, else by the project's CPU PatchMatch (mvs::run_mvs); colmap stereo_fusion into
// <workspace>/dense/fused.ply.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cloud/point_cloud.h"
#include "colmap/runner.h"
#include "mvs/mvs.h"

namespace mvs {

struct StereoOptions {
  std::filesystem::path workspace;  // holds sparse/ and, when masks were made, masks/ (mvs-masks/)
  std::filesystem::path image_dir;  // the images the sparse model names
  int max_image_size = 640;         // longest side of the dense images (0: as captured)
  MvsOptions mvs;
  int fusion_min_pixels = 5;        // stereo_fusion's min_num_pixels (COLMAP's default)
  std::optional<bool> colmap_cuda;  // default: ask `colmap -h`
  std::string colmap = "colmap";
  int threads = 2;
};

struct StereoResult {
  std::string engine;                       // "cpu-patchmatch" or "colmap-patch_match_stereo"
  MvsSummary mvs;                           // CPU engine only
  std::filesystem::path fused;              // <workspace>/dense/fused.ply
  cloud::PointCloud cloud;                  // what it holds: never empty
  std::vector<colmap::StageTiming> stages;  // every stage, COLMAP's and the project's
};

// Runs dense stereo. Throws colmap::ColmapError (a COLMAP stage failed or colmap is missing) or
// std::runtime_error (no sparse model, nothing fused, ...) with a message for the user.
StereoResult run_dense_stereo(const StereoOptions& options, const Progress& progress);

// True when `colmap -h` reports a CUDA build.
bool colmap_has_cuda(const std::string& colmap);

}  // namespace mvs
