// The photogrammetrist's figures of a sparse reconstruction: registered images, points, track
// lengths, reprojection error, time per stage, the turntable ring and each shot's angle error, and
// (when reference poses are known) the pose errors after a similarity alignment, as JSON (the top
// level of metrics.json) and as a table.
#pragma once

#include <iosfwd>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "scanfolder/scan_input.h"
#include "sfm/reference_poses.h"
#include "sfm/sparse_reconstruction.h"

namespace evaluation {

struct ShotFigures {
  std::string name;
  bool registered = false;
  std::optional<double> commanded_deg;
  std::optional<double> measured_deg;  // from the ring, in the commanded angles' sense
  std::optional<double> angle_error_deg;
  std::optional<double> position_error;      // after alignment, reference units
  std::optional<double> rotation_error_deg;  // after alignment
};

struct RingFigures {
  double radius = 0;
  double rms_residual = 0;        // model units
  double rms_residual_ratio = 0;  // of the radius
  std::optional<double> rms_angle_error_deg;
  std::optional<double> max_abs_angle_error_deg;
};

struct ReferenceFigures {
  int compared = 0;
  double ring_radius = 0;  // of the reference camera centres
  double max_position_error = 0;
  double max_position_error_ratio = 0;  // of the reference ring radius
  double mean_position_error = 0;
  double max_rotation_error_deg = 0;
  double mean_rotation_error_deg = 0;
};

// The turntable adjustment's figures ("turntable" mode).
struct AdjustmentFigures {
  std::string started_from;
  size_t points = 0;
  size_t observations = 0;
  double rms_error_px = 0;
  double angle_sigma_deg = 0;  // its prior on each shot's angle
  double slip_deg = 0;         // shots found further off were posed without it
  int rounds = 0;
  double seconds = 0;
  scanfolder::CameraIntrinsics camera;  // as adjusted
  struct Slip {
    std::string name;
    double offset_deg = 0;  // its adjusted angle's offset from the commanded one
  };
  std::vector<Slip> slipped;
};

struct Metrics {
  std::string mode;
  int images = 0;
  int registered = 0;
  double registered_ratio = 0;
  // "incremental+ring" and "turntable": how many the mapper registered (the others are posed
  // too); unset when the mapper did not run or built nothing.
  std::optional<int> mapper_registered;
  size_t points = 0;
  size_t observations = 0;
  double mean_track_length = 0;
  double mean_observations_per_image = 0;
  double mean_reprojection_error_px = 0;  // over all observations, recomputed from the model
  size_t pairs = 0;
  std::optional<std::pair<std::string, std::string>> initial_pair;
  std::optional<double> mask_kept_fraction;
  std::vector<colmap::StageTiming> stages;
  double total_seconds = 0;
  // Of the mapper's poses when the final ones were put on its ring; needs >= 3 registered images.
  std::optional<RingFigures> ring;
  std::optional<ReferenceFigures> reference;
  std::optional<AdjustmentFigures> adjustment;
  std::vector<ShotFigures> shots;
};

// Figures of a finished reconstruction; `reference` views are matched to shots by file name.
Metrics compute_metrics(const scanfolder::ScanInput& input, const sfm::ReconstructResult& result,
                        const std::vector<sfm::ReferenceView>* reference = nullptr);

nlohmann::json to_json(const Metrics& metrics);
void print_table(const Metrics& metrics, std::ostream& out);

}  // namespace evaluation
