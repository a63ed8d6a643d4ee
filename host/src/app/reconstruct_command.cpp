#include "app/reconstruct_command.h"

#include <unistd.h>
#include <CLI/CLI.hpp>

#include <array>
#include <iostream>
#include <memory>

#include "colmap/runner.h"
#include "pipeline/reconstruction.h"

namespace app {
namespace {

// Empty text (option not given) is no path.
std::optional<std::filesystem::path> optional_path(const std::string& text) {
  return text.empty() ? std::nullopt : std::optional<std::filesystem::path>(text);
}

// Text options for the paths; CLI11 fills them before the callback turns them into paths.
struct PathOptions {
  std::string out, angles, ground_truth, calibration;
  std::string profile = pipeline::default_profile().string();

  // Into a ReconstructCommand or a CalibrateCommand: both have these five paths.
  template <class Command>
  void apply_to(Command& command) const {
    command.out = optional_path(out);
    command.angles = optional_path(angles);
    command.ground_truth = optional_path(ground_truth);
    command.calibration = optional_path(calibration);
    command.profile = profile;
  }
};

}  // namespace

void add_reconstruct_command(CLI::App& app, int* exit_code) {
  auto command = std::make_shared<pipeline::ReconstructCommand>();
  auto paths = std::make_shared<PathOptions>();
  CLI::App* sub = app.add_subcommand("reconstruct",
                                     "Build the cleaned, coloured point cloud from a scan folder "
                                     "(sparse model, dense cloud, metrics)");
  sub->add_option("dir", command->input, "Scan folder, or a plain folder of images")
      ->required()
      ->check(CLI::ExistingDirectory);
  sub->add_option("--out", paths->out,
                  "Output folder (default <scan>/reconstruction; required for a plain folder)");
  sub->add_option("--angles", paths->angles,
                  "Angle list: \"NAME DEG\" lines, or Middlebury's *_ang.txt")
      ->check(CLI::ExistingFile);
  sub->add_option("--ground-truth", paths->ground_truth,
                  "Reference poses (Middlebury *_par.txt) to compare with")
      ->check(CLI::ExistingFile);
  sub->add_option("--calibration", paths->calibration,
                  "Turntable calibration (default <profile>.calibration.json when present)");
  sub->add_option("--profile", paths->profile,
                  "Machine profile whose calibration is used (default " + paths->profile + ")");
  sub->add_flag("--uncalibrated", command->uncalibrated, "Ignore any turntable calibration");
  sub->add_flag("!--no-masks", command->masks,
                "Extract features everywhere, not only on the object");
  sub->add_flag_callback(
         "--mapper-poses",
         [command] { command->poses = pipeline::ReconstructCommand::Poses::kMapper; },
         "Keep COLMAP's mapper's poses instead of the turntable adjustment's")
      ->excludes(sub->add_flag_callback(
          "--ring-poses",
          [command] { command->poses = pipeline::ReconstructCommand::Poses::kRing; },
          "Pose each shot on the ring fitted to the mapper's poses, without the adjustment"));
  sub->add_option("--neighbours", command->neighbours,
                  "Match each image with this many on either side")
      ->check(CLI::Range(1, 1000));
  sub->add_option("--threads", command->threads, "Threads for COLMAP (-1: all cores)");
  sub->add_option("--colmap", command->colmap, "COLMAP program")
      ->check(CLI::Validator(
          [](std::string& program) { return colmap::program_problem(program).value_or(""); }, "",
          "colmap"));
  sub->add_flag("!--sparse-only", command->dense, "Stop after the sparse model (no dense cloud)");
  sub->add_flag("!--no-mesh", command->mesh,
                "No mesh (by default mesh.stl, .glb, .obj and .ply from the cleaned cloud)");
  sub->add_flag("--open-bottom", command->open_bottom,
                "Leave the mesh's unseen underside open to Poisson, not flat at the platter");
  sub->add_flag("--texture", command->texture,
                "mesh.glb with a texture atlas from the photographs instead of vertex colours");
  sub->add_flag("!--keep-platter", command->remove_platter,
                "Keep the turntable's platter in a scan's cloud (it is cut by default)");
  sub->add_flag("--keep-workspace", command->keep_workspace,
                "Keep the dense stage's undistorted images and depth maps (pruned by default)");
  sub->add_option("--dense-size", command->dense_image_size,
                  "Longest side of the images for dense stereo (0: as captured)")
      ->check(CLI::Range(0, 100000));
  sub->add_option("--dbscan-eps", command->dbscan_eps,
                  "DBSCAN radius in model units (0: automatic, from the k-distance curve)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--dbscan-min-points", command->dbscan_min_points, "DBSCAN MinPts")
      ->check(CLI::Range(2, 100000));
  sub->callback([command, paths, exit_code] {
    paths->apply_to(*command);
    command->interactive = isatty(STDOUT_FILENO) != 0;
    *exit_code = pipeline::run_reconstruct(*command, std::cout, std::cerr);
  });
}

void add_calibrate_command(CLI::App& app, int* exit_code) {
  auto command = std::make_shared<pipeline::CalibrateCommand>();
  auto paths = std::make_shared<PathOptions>();
  CLI::App* sub = app.add_subcommand("calibrate", "Fit the turntable ring from a successful scan");
  sub->add_option("dir", command->input,
                  "Scan folder (or plain folder) reconstructed without calibration")
      ->required()
      ->check(CLI::ExistingDirectory);
  sub->add_option("--out", paths->out, "Where `reconstruct` wrote its output (its --out)");
  sub->add_option("--angles", paths->angles, "Angle list for a plain folder")
      ->check(CLI::ExistingFile);
  sub->add_option("--ground-truth", paths->ground_truth,
                  "Fit from these reference poses (Middlebury *_par.txt) instead")
      ->check(CLI::ExistingFile);
  sub->add_option("--calibration", paths->calibration,
                  "Where to store it (default <profile>.calibration.json, beside the profile)");
  sub->add_option("--profile", paths->profile,
                  "Machine profile it belongs to (default " + paths->profile + ")");
  sub->callback([command, paths, exit_code] {
    paths->apply_to(*command);
    *exit_code = pipeline::run_calibrate(*command, std::cout, std::cerr);
  });
}

}  // namespace app
