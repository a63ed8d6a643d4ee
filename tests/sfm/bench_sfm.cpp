// bench-sfm: the sparse stage against plain COLMAP (feature_extractor, exhaustive_matcher, mapper:
// no masks, no pair list, no turntable) on the same images, in one run, and against plain COLMAP
// given this stage's object masks (where the unmasked run fails on the still background, this one
// still times exhaustive matching against the pair list). The sparse stage runs twice: with the
// turntable adjustment (the default) and with the shots posed on the mapper's ring (the mode
// before it, --ring-poses). Prints name=value lines: wall time, registered images, mean
// reprojection error and (with a reference) the largest rotation error of each, the ratios, and
// the adjustment's own seconds against its target (5 s for 80 shots).
//
//   bench_sfm IMAGE_DIR ANGLE_LIST [REFERENCE_PAR_TXT] [NAME]
//   bench_sfm --sim SHOTS      (a scan of SHOTS images rendered by the simulator, 640x480)
// With a reference file (the simulator's true poses for --sim), the turntable calibration comes
// from it and a calibrated run is timed too (the case where the incremental mapper cannot
// start, as on dinoSparseRing). Rendering is not timed.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "colmap/runner.h"
#include "evaluation/sparse_metrics.h"
#include "pipeline/reconstruction.h"
#include "scanfolder/angle_list.h"
#include "sfm/masks.h"
#include "sim_scan_writer.h"

namespace {

namespace fs = std::filesystem;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Plain COLMAP on the folder, with the sparse stage's object masks when `masked` (made before the
// clock starts); the largest model's figures, or zeros when the mapper built none.
evaluation::Metrics plain_colmap(const scanfolder::ScanInput& input, const fs::path& ws,
                                 bool masked, double* seconds) {
  fs::remove_all(ws);
  fs::create_directories(ws / "mapper");
  const std::string db = (ws / "database.db").string(), images = input.image_dir.string();
  std::vector<std::string> extract = {"--database_path",
                                      db,
                                      "--image_path",
                                      images,
                                      "--ImageReader.single_camera",
                                      "1",
                                      "--SiftExtraction.use_gpu",
                                      "0",
                                      "--SiftExtraction.num_threads",
                                      "2"};
  if (masked) {
    std::vector<std::string> names;
    for (const scanfolder::Shot& shot : input.shots) names.push_back(shot.name);
    sfm::write_masks(input.image_dir, names, input.background, ws / "masks", sfm::MaskOptions{});
    extract.insert(extract.end(), {"--ImageReader.mask_path", (ws / "masks").string()});
  }
  colmap::ColmapRunner colmap(ws / "logs", {});
  const auto start = std::chrono::steady_clock::now();
  colmap.run("features", "feature_extractor", extract);
  colmap.run(
      "matching", "exhaustive_matcher",
      {"--database_path", db, "--SiftMatching.use_gpu", "0", "--SiftMatching.num_threads", "2"});
  try {
    colmap.run("mapping", "mapper",
               {"--database_path", db, "--image_path", images, "--output_path",
                (ws / "mapper").string(), "--Mapper.num_threads", "2"});
  } catch (const colmap::ColmapError&) {
    // A mapper that finds no initial pair is a result of the baseline: nothing registered.
  }
  *seconds = seconds_since(start);
  sfm::ReconstructResult result;
  for (const fs::directory_entry& entry : fs::directory_iterator(ws / "mapper")) {
    if (!colmap::has_binary_model(entry.path())) continue;
    colmap::Model model = colmap::read_binary_model(entry.path());
    if (model.images.size() > result.model.images.size()) result.model = std::move(model);
  }
  result.stages = colmap.timings();
  return evaluation::compute_metrics(input, result);
}

// The sparse stage of `scanhost reconstruct`, timed from the outside.
evaluation::Metrics ours(pipeline::ReconstructCommand command, double* seconds) {
  std::ostringstream progress;
  const auto start = std::chrono::steady_clock::now();
  const pipeline::SparseStage stage = pipeline::run_sparse_stage(command, progress);
  *seconds = seconds_since(start);
  return stage.metrics;
}

void print(const std::string& prefix, const evaluation::Metrics& m, double seconds) {
  std::cout << prefix << "_seconds=" << seconds << '\n'
            << prefix << "_registered=" << m.registered << '\n'
            << prefix << "_points=" << m.points << '\n'
            << prefix << "_reprojection_px=" << m.mean_reprojection_error_px << '\n';
  if (m.reference) {
    std::cout << prefix << "_max_rotation_error_deg=" << m.reference->max_rotation_error_deg
              << '\n';
  }
  // Posed on the mapper's ring: how many the mapper itself registered.
  if (m.mapper_registered) {
    std::cout << prefix << "_mapper_registered=" << *m.mapper_registered << '\n';
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: bench_sfm IMAGE_DIR ANGLE_LIST [REFERENCE_PAR_TXT] [NAME]\n"
                 "       bench_sfm --sim SHOTS\n";
    return 2;
  }
  const bool sim = std::string(argv[1]) == "--sim";
  const fs::path ws = fs::temp_directory_path() / ("bench-sfm-" + std::to_string(getpid()));
  try {
    pipeline::ReconstructCommand command;
    std::optional<fs::path> reference;
    std::string name;
    if (sim) {
      const int shots = std::stoi(argv[2]);
      if (shots < 3) throw std::runtime_error("--sim needs at least 3 shots");
      command.input = ws / "scan";
      sfm_test::write_sim_scan(command.input, shots);
      reference = command.input / "truth_par.txt";
      name = "sim" + std::to_string(shots);
    } else {
      command.input = argv[1];
      command.angles = fs::path(argv[2]);
      if (argc > 3) reference = fs::path(argv[3]);
      name = argc > 4 ? argv[4] : fs::path(argv[1]).filename().string();
    }
    command.out = ws / "ours";
    command.uncalibrated = true;
    command.ground_truth = reference;
    scanfolder::ScanInput input = scanfolder::open_input(command.input);
    if (command.angles)
      scanfolder::apply_angles(input, scanfolder::read_angle_list(*command.angles));
    std::cout << "set=" << name << "\nimages=" << input.shots.size() << '\n';

    double plain_s = 0, masked_s = 0, ours_s = 0;
    const evaluation::Metrics plain = plain_colmap(input, ws / "plain", false, &plain_s);
    print("colmap_exhaustive", plain, plain_s);
    const evaluation::Metrics masked = plain_colmap(input, ws / "plain-masked", true, &masked_s);
    print("colmap_exhaustive_masked", masked, masked_s);
    try {
      const evaluation::Metrics turntable = ours(command, &ours_s);
      print("scanhost_turntable", turntable, ours_s);
      std::cout << "speedup_turntable=" << plain_s / ours_s << '\n'
                << "speedup_turntable_vs_masked=" << masked_s / ours_s << '\n';
      pipeline::ReconstructCommand ring_command = command;
      ring_command.poses = pipeline::ReconstructCommand::Poses::kRing;
      ring_command.out = ws / "ring";
      double ring_s = 0;
      const evaluation::Metrics ring = ours(ring_command, &ring_s);
      print("scanhost_ring", ring, ring_s);
      if (turntable.reference && ring.reference && ring.reference->max_rotation_error_deg > 0) {
        std::cout << "rotation_error_ratio_turntable_vs_ring="
                  << turntable.reference->max_rotation_error_deg /
                         ring.reference->max_rotation_error_deg
                  << '\n';
      }
      if (turntable.adjustment) {
        // The target: 5 s for 80 shots, in proportion for fewer.
        const double target = 5.0 * static_cast<double>(input.shots.size()) / 80;
        std::cout << "turntable_adjustment_seconds=" << turntable.adjustment->seconds << '\n'
                  << "target_adjustment_seconds=" << target << '\n'
                  << "meets_adjustment_seconds="
                  << (turntable.adjustment->seconds <= target ? "yes" : "no") << '\n';
      }
    } catch (const std::runtime_error& e) {
      // The mapper cannot start on this set (dinoSparseRing) and no profile places the camera.
      std::cout << "scanhost_turntable_registered=0\n";
      std::cerr << "bench_sfm: " << e.what() << '\n';
    }

    if (reference) {
      pipeline::CalibrateCommand calibrate;
      calibrate.input = command.input;
      calibrate.angles = command.angles;
      calibrate.ground_truth = *reference;
      calibrate.calibration = ws / "calibration.json";
      std::ostringstream out, err;
      if (pipeline::run_calibrate(calibrate, out, err) != 0) throw std::runtime_error(err.str());
      command.uncalibrated = false;
      command.calibration = calibrate.calibration;
      command.out = ws / "calibrated";
      double calibrated_s = 0;
      const evaluation::Metrics calibrated = ours(command, &calibrated_s);
      print("scanhost_calibrated", calibrated, calibrated_s);
      std::cout << "speedup_calibrated=" << plain_s / calibrated_s << '\n'
                << "speedup_calibrated_vs_masked=" << masked_s / calibrated_s << '\n';
    }
    fs::remove_all(ws);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "bench_sfm: " << e.what() << '\n';
    fs::remove_all(ws);
    return 1;
  }
}
