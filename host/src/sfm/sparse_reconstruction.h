// Turntable-aware structure from motion with the COLMAP 3.8 program: masks, feature extraction,
// matching of turntable neighbours only, then the poses. With commanded angles (unless
// `turntable_adjustment` is off), the turntable bundle adjustment (sfm/turntable_adjustment.h)
// poses every shot on one axis: it starts from the
// turntable calibration when there is one, else from the ring fitted to the incremental mapper's
// model (its first pair well apart in angle), else from the profile's camera placement (a scan
// the mapper cannot start on). Otherwise, or when the adjustment fits too little, the mapper's
// poses, put on its ring when they make one, or (calibrated) the poses at the commanded angles
// with the points triangulated and adjusted.
//
// Workspace layout: database.db, image-list.txt, pairs.txt, masks/, logs/<stage>.log, mapper/
// (the mapper's models) and incremental/ (the one kept, principal point refined), adjusted/ (the
// turntable adjustment's text model), posed/ + triangulated/ (poses from a ring), and sparse/:
// the final model.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "colmap/model.h"
#include "colmap/runner.h"
#include "scanfolder/scan_input.h"
#include "sfm/masks.h"
#include "sfm/turntable_adjustment.h"
#include "sfm/turntable_calibration.h"
#include "sfm/turntable_poses.h"

namespace sfm {

struct ReconstructOptions {
  std::filesystem::path workspace;                  // created; earlier results in it are replaced
  std::optional<TurntableCalibration> calibration;  // poses from the commanded angles
  size_t neighbours = 3;   // each shot is matched with this many on either side in angle
  bool masks = true;       // object masks from the background
  bool ring_poses = true;  // incremental with commanded angles: pose the shots on the fitted ring
  // With commanded angles: the turntable adjustment poses the shots (false: --mapper-poses).
  bool turntable_adjustment = true;
  AdjustmentOptions adjustment;             // refine_intrinsics is set from what is known
  std::optional<NominalTurntable> nominal;  // where it starts without a calibration or a ring
  MaskOptions mask_options;
  int threads = 2;                   // for COLMAP's extraction, matching and mapping; -1: all cores
  double initial_pair_min_deg = 20;  // the mapper's first pair is this far apart at least...
  double initial_pair_max_deg = 60;  // ...and at most
  std::string colmap = "colmap";     // program name or path
  colmap::ColmapRunner::Progress progress;  // one line per stage; may be empty
};

struct ReconstructResult {
  colmap::Model model;
  // "turntable" (the turntable adjustment), "incremental", "incremental+ring" (posed on its
  // ring) or "calibrated" (poses at the commanded angles)
  std::string mode;
  std::vector<colmap::StageTiming> stages;
  std::optional<MaskSummary> masks;
  size_t pairs = 0;                                                 // image pairs matched
  std::optional<std::pair<std::string, std::string>> initial_pair;  // incremental only
  std::filesystem::path model_dir;                                  // <workspace>/sparse
  // "incremental+ring": the mapper's model, with the poses the images alone gave (the ring and
  // each shot's angle error are measured on it).
  std::optional<colmap::Model> mapper_model;
  // "turntable": the adjustment's figures (its points dropped: they are the model's), where it
  // started, and how many shots the mapper registered when it ran.
  std::optional<AdjustmentResult> adjustment;
  std::string adjustment_start;
  std::optional<int> mapper_registered;
};

// Runs the whole sparse reconstruction. Throws colmap::ColmapError (stage failed, colmap missing)
// or std::runtime_error (bad input, no model) with a message for the user.
ReconstructResult reconstruct(const scanfolder::ScanInput& input,
                              const ReconstructOptions& options);

// Most a shot may be off its commanded angle on the mapper's ring for the poses to be put on the
// ring: more is a turntable that slipped (or not a turntable). Middlebury's temple: up to 0.65°.
constexpr double kMaxRingAngleErrorDeg = 1.5;

// Widest gap the registered shots may leave round the turn for a ring fitted to them to pose the
// others: a ring from shots within less than half a turn is extrapolated too far.
constexpr double kMaxRingGapDeg = 180;

// The ring fitted to the mapper's model when every shot can be posed on it (options.ring_poses,
// commanded angles, registered shots round at least half the turn (kMaxRingGapDeg), the centres
// on a ring within kMaxRingResidualRatio, each angle within kMaxRingAngleErrorDeg); the reason
// either way goes to options.progress.
std::optional<TurntableCalibration> ring_for_poses(const scanfolder::ScanInput& input,
                                                   const colmap::Model& mapped,
                                                   const ReconstructOptions& options);

// Camera parameters in COLMAP's order for the model named in `camera`.
std::vector<double> colmap_params(const scanfolder::CameraIntrinsics& camera);

}  // namespace sfm
