// A scan folder rendered by the simulator's virtual camera (sim/render.h), for the sfm and dense
// tests and bench-sfm: a vase (or another object) on the textured platter in front of a still
// backdrop, `shots` evenly spaced
// shots over one turn (640x480 unless told), the camera's true intrinsics in scan.json (as a
// calibrated camera's would be) and each shot's true pose kept for the comparison.
#pragma once

#include <opencv2/core.hpp>

#include <filesystem>
#include <vector>

#include "geometry/pose.h"
#include "scanfolder/scan_input.h"
#include "sim/scene.h"

namespace sfm_test {

struct SimScan {
  std::vector<cv::Mat> labels;        // sim::Part per pixel, per shot
  std::vector<double> angles_deg;     // the platter's true (= commanded) angle per shot
  std::vector<geometry::Pose> poses;  // platter frame to camera, per shot
  scanfolder::CameraIntrinsics camera;
};

struct SimScanOptions {
  int shots = 24;
  int width = 640;  // pixels; the height is 3/4 of it (the simulator's own size is 1280)
  sim::ObjectKind object = sim::ObjectKind::kVase;
  std::filesystem::path bunny_ply;  // needed for the bunny
  float object_scale = 1;           // of the object's built-in size
  float platter_tilt_deg = 0;       // the platter's top off the rotation axis (it wobbles)
  bool printed_platter = false;     // a printed pattern on the platter, not the rubber mat
  // Also groundtruth/object.ply and groundtruth/cameras/NNNN.json, as `scanhost scan --sim`
  // writes them (static shots: the platter's angle is the commanded one).
  bool ground_truth = false;
};

// Writes images/NNNN.jpg, journal.jsonl and scan.json under `root`, and the true poses as
// reference views (Middlebury's *_par.txt form) in `root`/truth_par.txt. Throws when a file fails.
SimScan write_sim_scan(const std::filesystem::path& root, const SimScanOptions& options);
inline SimScan write_sim_scan(const std::filesystem::path& root, int shots) {
  SimScanOptions options;
  options.shots = shots;
  return write_sim_scan(root, options);
}

}  // namespace sfm_test
