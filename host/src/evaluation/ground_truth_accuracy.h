// The dense cloud judged against a simulated scan's ground truth (groundtruth/object.ply and
// groundtruth/cameras/NNNN.json, written by `scanhost scan --sim`): the reconstruction's frame is
// arbitrary, so the similarity that takes its camera centres onto the true ones brings the cloud
// into the platter frame, then report/cloud_accuracy.h measures it. Capture -> cloud only.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "cloud/point_cloud.h"
#include "colmap/model.h"
#include "evaluation/cloud_accuracy.h"
#include "geometry/alignment.h"
#include "geometry/pose.h"

namespace evaluation {

struct ScanGroundTruth {
  cloud::TriangleMesh mesh;                     // platter frame, mm
  std::map<std::string, geometry::Pose> poses;  // platter to camera, by image file stem ("0003")
};

// The scan folder's ground truth, or nothing when it has no groundtruth/object.ply or no
// groundtruth/cameras/*.json. Throws std::runtime_error naming a file that is unreadable.
std::optional<ScanGroundTruth> read_scan_ground_truth(const std::filesystem::path& scan_root);

struct GroundTruthFit {
  geometry::Similarity alignment;  // model frame -> platter frame
  int cameras = 0;                 // registered images with a true pose
  double camera_rms = 0;           // of the aligned camera centres against the true ones, mm
};

// Aligns the model's camera centres onto the true ones (images matched by file stem). Throws
// std::runtime_error when fewer than 3 match.
GroundTruthFit fit_to_ground_truth(const colmap::Model& model, const ScanGroundTruth& truth);

struct GroundTruthReport {
  GroundTruthFit fit;
  CloudAccuracy accuracy;
};

// Reads `cloud_ply`, brings it into the ground truth's frame and measures it.
GroundTruthReport measure_against_ground_truth(const std::filesystem::path& cloud_ply,
                                               const colmap::Model& model,
                                               const ScanGroundTruth& truth,
                                               const AccuracyOptions& options = {});

void print_ground_truth(const GroundTruthReport& report, std::ostream& out);

}  // namespace evaluation
