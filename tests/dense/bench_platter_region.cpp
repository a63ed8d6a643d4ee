// bench-dense, third part: what leaving the platter's region out of the dense stage saves
// (mvs/platter_region.h). Two simulator scans, each reconstructed twice in this process, with
// the region left out (the default) and with every pixel matched (the baseline: `--keep-platter`,
// which also skips the cut, outside the PatchMatch's time): the PatchMatch's seconds, the pixels
// left out, and the ratio. A box a tenth of the platter's width (24 mm, 24 shots at 1280x960,
// full-size dense images, printed platter), where most of the platter lies outside the working
// volume, and the bunny (36 shots at 640x480, calibrated), which covers most of it.
//
//   bench_platter_region [DIR]   (/tmp/bench-platter-region)
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "pipeline/reconstruction.h"
#include "sim_scan_writer.h"

namespace fs = std::filesystem;

namespace {

struct Run {
  double mvs_seconds = 0;
  size_t platter_pixels = 0, fused_points = 0;
};

bool reconstruct(const fs::path& scan, const pipeline::ReconstructCommand& base, bool region,
                 Run* run) {
  pipeline::ReconstructCommand command = base;
  command.remove_platter = region;
  command.out = scan / (region ? "with-region" : "every-pixel");
  std::ostringstream log;
  if (pipeline::run_reconstruct(command, log, std::cerr) != 0) {
    std::cerr << log.str();
    return false;
  }
  const nlohmann::json dense =
      nlohmann::json::parse(std::ifstream(*command.out / "metrics.json")).at("dense");
  run->mvs_seconds = dense.at("mvs").at("seconds").get<double>();
  run->platter_pixels = dense.at("mvs").at("platter_pixels").get<size_t>();
  run->fused_points = dense.at("fused_points").get<size_t>();
  return true;
}

// Prints the case's lines; false when a reconstruction failed.
bool bench(const std::string& name, const fs::path& scan, const sfm_test::SimScanOptions& options,
           pipeline::ReconstructCommand command, double target_ratio) {
  fs::remove_all(scan);
  sfm_test::write_sim_scan(scan, options);
  command.input = scan;
  if (!command.uncalibrated) {
    pipeline::CalibrateCommand calibrate;
    calibrate.input = scan;
    calibrate.ground_truth = scan / "truth_par.txt";
    calibrate.calibration = command.calibration = scan / "turntable.calibration.json";
    std::ostringstream log;
    if (pipeline::run_calibrate(calibrate, log, std::cerr) != 0) return false;
  }
  Run with, without;
  if (!reconstruct(scan, command, false, &without) || !reconstruct(scan, command, true, &with)) {
    return false;
  }
  const double ratio = with.mvs_seconds / without.mvs_seconds;
  std::printf("%s_mvs_seconds=%.1f\n%s_mvs_seconds_every_pixel=%.1f\n", name.c_str(),
              with.mvs_seconds, name.c_str(), without.mvs_seconds);
  std::printf("%s_mvs_seconds_ratio=%.3f\n", name.c_str(), ratio);
  std::printf("%s_platter_pixels=%zu\n%s_fused_points=%zu\n%s_fused_points_every_pixel=%zu\n",
              name.c_str(), with.platter_pixels, name.c_str(), with.fused_points, name.c_str(),
              without.fused_points);
  std::printf("target_%s_mvs_seconds_ratio=%.2f\nmeets_%s_mvs_seconds_ratio=%s\n", name.c_str(),
              target_ratio, name.c_str(), ratio <= target_ratio ? "yes" : "no");
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  const fs::path root =
      argc > 1 ? fs::path(argv[1]) : fs::temp_directory_path() / "bench-platter-region";
  const fs::path bunny = fs::path(SCANNER_PROJECT_DATA_DIR) / "meshes" / "bunny.ply";
  if (!fs::is_regular_file(bunny)) {
    std::fprintf(stderr, "bench_platter_region: reference data missing: %s\n", bunny.c_str());
    return 1;
  }
  sfm_test::SimScanOptions small;
  small.width = 1280;
  small.object = sim::ObjectKind::kBox;
  small.object_scale = 0.3f;
  small.printed_platter = true;
  small.ground_truth = true;
  pipeline::ReconstructCommand small_command;
  small_command.uncalibrated = true;
  small_command.dense_image_size = 0;
  sfm_test::SimScanOptions big;
  big.shots = 36;
  big.object = sim::ObjectKind::kBunny;
  big.bunny_ply = bunny;
  big.ground_truth = true;
  // The small box's platter is mostly outside the volume: a tenth of the time at least should go.
  // The bunny's is mostly inside it: only that nothing is lost.
  const bool ok = bench("small_box", root / "small-box", small, small_command, 0.9) &&
                  bench("bunny", root / "bunny", big, {}, 1.0);
  return ok ? 0 : 1;
}
