// `scanhost reconstruct` (sparse part) and `scanhost calibrate`: options as the command line gives
// them, and the runs that print progress, the metrics table and clear errors.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

#include "report/metrics.h"
#include "scan/scan_folder.h"
#include "sfm/pipeline.h"

namespace CLI {
class App;
}

namespace sfm {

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
  bool ring_poses = true;  // uncalibrated, with angles: pose the shots on the mapper's ring
  size_t neighbours = 3;
  int threads = 2;
  std::string colmap = "colmap";
  // The dense stage (mvs::run_dense) after the sparse one.
  bool dense = true;
  bool mesh = false;             // also a Poisson mesh
  bool remove_platter = true;    // cut the platter from a scan folder's cloud (--keep-platter)
  int dense_image_size = 640;    // longest side of the dense images (0: as captured)
  float dbscan_eps = 0;          // 0: automatic, from the k-distance curve
  size_t dbscan_min_points = 10;
};

struct CalibrateCommand {
  std::filesystem::path input;
  std::optional<std::filesystem::path> out;  // where `reconstruct` wrote its model
  std::optional<std::filesystem::path> angles;
  std::optional<std::filesystem::path> ground_truth;  // fit from these poses, not from a model
  std::optional<std::filesystem::path> calibration;   // where to store it (default: beside profile)
  std::filesystem::path profile = default_profile();  // the machine profile it belongs to
};

// What the sparse stage leaves for the stages after it (dense reconstruction): the input, the
// workspace (<workspace>/sparse is the model, <workspace>/masks the masks) and the metrics, which
// later stages extend and write again to <workspace>/metrics.json.
struct SparseStage {
  scan::ScanInput input;
  std::filesystem::path workspace;
  ReconstructResult result;
  report::Metrics metrics;
};

// The sparse stage of `reconstruct`: progress lines on `out`, metrics.json written. Throws
// ColmapError or std::runtime_error with a message for the user.
SparseStage run_sparse_stage(const ReconstructCommand& command, std::ostream& out);

// Add `reconstruct` and `calibrate` to the command line; their callbacks set *exit_code.
void add_reconstruct_command(CLI::App& app, int* exit_code);
void add_calibrate_command(CLI::App& app, int* exit_code);

// Both return the process exit status: 0 done, 1 failed (the reason on `err`).
int run_reconstruct(const ReconstructCommand& command, std::ostream& out, std::ostream& err);
int run_calibrate(const CalibrateCommand& command, std::ostream& out, std::ostream& err);

// The workspace of an input: --out when given, else <scan>/reconstruction for a scan folder.
// Throws for a plain folder without --out, or an --out inside a plain folder of images (the
// input folder is never written to).
std::filesystem::path workspace_for(const std::filesystem::path& input, bool is_scan_folder,
                                    const std::optional<std::filesystem::path>& out);

}  // namespace sfm
