// Turntable-aware structure from motion with the COLMAP 3.8 program: masks, feature extraction,
// matching of turntable neighbours only, then either the incremental mapper started from a pair
// well apart in angle, or (with a turntable calibration) poses from the commanded angles,
// triangulation and bundle adjustment.
//
// Workspace layout: database.db, image-list.txt, pairs.txt, masks/, logs/<stage>.log, mapper/
// (the mapper's models) or posed/ + triangulated/ (calibrated), and sparse/: the chosen model.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "scan/scan_folder.h"
#include "sfm/colmap_model.h"
#include "sfm/colmap_runner.h"
#include "sfm/masks.h"
#include "sfm/turntable_calibration.h"

namespace sfm {

struct ReconstructOptions {
  std::filesystem::path workspace;                  // created; earlier results in it are replaced
  std::optional<TurntableCalibration> calibration;  // poses from the commanded angles
  size_t neighbours = 3;  // each shot is matched with this many on either side in angle
  bool masks = true;      // object masks from the background
  MaskOptions mask_options;
  int threads = 2;                   // for COLMAP's extraction, matching and mapping; -1: all cores
  double initial_pair_min_deg = 20;  // the mapper's first pair is this far apart at least...
  double initial_pair_max_deg = 60;  // ...and at most
  std::string colmap = "colmap";     // program name or path
  ColmapRunner::Progress progress;   // one line per stage; may be empty
};

struct ReconstructResult {
  Model model;
  std::string mode;  // "incremental" or "calibrated"
  std::vector<StageTiming> stages;
  std::optional<MaskSummary> masks;
  size_t pairs = 0;                                                 // image pairs matched
  std::optional<std::pair<std::string, std::string>> initial_pair;  // incremental only
  std::filesystem::path model_dir;                                  // <workspace>/sparse
};

// Runs the whole sparse reconstruction. Throws ColmapError (stage failed, colmap missing) or
// std::runtime_error (bad input, no model) with a message for the user.
ReconstructResult reconstruct(const scan::ScanInput& input, const ReconstructOptions& options);

// Camera parameters in COLMAP's order for the model named in `camera`.
std::vector<double> colmap_params(const scan::CameraIntrinsics& camera);

}  // namespace sfm
