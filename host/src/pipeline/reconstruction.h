// The reconstruction, orchestrated: `scanhost reconstruct` (sparse stage, dense stage, the
// evaluation against a simulated scan's ground truth, metrics.json written once, the workspace
// pruned) and `scanhost calibrate`. Options arrive as the command line gives them (app/); progress
// and the tables go to `out`, errors to `err`.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

#include "evaluation/sparse_metrics.h"
#include "scanfolder/scan_input.h"
#include "sfm/sparse_reconstruction.h"

namespace pipeline {

// The machine profile built in (mechanics/profile/turntable.toml of the source tree).
std::filesystem::path default_profile();

struct ReconstructCommand {
  std::filesystem::path input;                  // scan folder or plain folder of images
  std::optional<std::filesystem::path> out;     // default <scan>/reconstruction; required for plain
  std::optional<std::filesystem::path> angles;  // angle list for a plain folder
  std::optional<std::filesystem::path> ground_truth;  // reference poses (Middlebury *_par.txt)
  std::optional<std::filesystem::path> calibration;   // default: beside the machine profile
  std::filesystem::path profile = default_profile();  // the machine the scan was taken on
  bool uncalibrated = false;                          // ignore any turntable calibration
  bool masks = true;
  // How shots with angles are posed: the turntable adjustment; the mapper's poses put on their
  // ring (--ring-poses, as before the adjustment); the mapper's poses as they are
  // (--mapper-poses).
  enum class Poses { kTurntable, kRing, kMapper };
  Poses poses = Poses::kTurntable;
  size_t neighbours = 3;
  int threads = 2;
  std::string colmap = "colmap";
  // The dense stage after the sparse one.
  bool dense = true;
  bool mesh = true;            // the mesh stage after the dense one (--no-mesh)
  bool open_bottom = false;    // leave the mesh's unseen underside as Poisson closes it
  bool texture = false;        // mesh.glb with a texture atlas from the photographs
  bool remove_platter = true;  // cut the platter from a scan folder's cloud (--keep-platter)
  int dense_image_size = 640;  // longest side of the dense images (0: as captured)
  float dbscan_eps = 0;        // 0: automatic, from the k-distance curve
  size_t dbscan_min_points = 10;
  bool keep_workspace = false;  // keep the dense stage's undistorted images and depth maps
  bool interactive = false;     // `out` is a terminal: per-view progress redrawn in place
};

struct CalibrateCommand {
  std::filesystem::path input;
  std::optional<std::filesystem::path> out;  // where `reconstruct` wrote its model
  std::optional<std::filesystem::path> angles;
  std::optional<std::filesystem::path> ground_truth;  // fit from these poses, not from a model
  std::optional<std::filesystem::path> calibration;   // where to store it (default: beside profile)
  std::filesystem::path profile = default_profile();  // the machine profile it belongs to
};

// What the sparse stage leaves for the stages after it: the input, the workspace
// (<workspace>/sparse is the model, <workspace>/masks the masks) and its figures.
struct SparseStage {
  scanfolder::ScanInput input;
  std::filesystem::path workspace;
  sfm::ReconstructResult result;
  evaluation::Metrics metrics;
};

// The sparse stage of `reconstruct` in a workspace it claims (pipeline/workspace.h): progress
// lines on `out`. Throws colmap::ColmapError or std::runtime_error with a message for the user.
SparseStage run_sparse_stage(const ReconstructCommand& command, std::ostream& out);

// Both return the process exit status: 0 done, 1 failed (the reason on `err`).
int run_reconstruct(const ReconstructCommand& command, std::ostream& out, std::ostream& err);
int run_calibrate(const CalibrateCommand& command, std::ostream& out, std::ostream& err);

}  // namespace pipeline
