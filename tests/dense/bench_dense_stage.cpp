// bench-dense, second part: the whole dense stage on an 80-view simulator scan. The bunny is
// rendered at the simulator's default 1280x960 (tests/sfm/sim_scan_writer.h, with groundtruth/),
// the ring calibrated from the true poses and the sparse stage run (neither timed); then the
// dense stage as `scanhost reconstruct` runs it, at its defaults (640 px views), is timed, and
// judged against the true mesh. Prints name=value lines. No baseline runs beside it: COLMAP's
// own patch_match_stereo needs CUDA, which Debian's COLMAP lacks.
//
//   bench_dense_stage [SHOTS [WIDTH [DIR]]]   (80, 1280, /tmp/bench-dense-stage)
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "pipeline/reconstruction.h"
#include "sim_scan_writer.h"

namespace fs = std::filesystem;

namespace {

double load_average() {
  double one = -1;
  std::ifstream("/proc/loadavg") >> one;
  return one;
}

}  // namespace

int main(int argc, char** argv) {
  const int shots = argc > 1 ? std::stoi(argv[1]) : 80;
  const int width = argc > 2 ? std::stoi(argv[2]) : 1280;
  const fs::path scan =
      argc > 3 ? fs::path(argv[3]) : fs::temp_directory_path() / "bench-dense-stage";
  const fs::path bunny = fs::path(SCANNER_PROJECT_DATA_DIR) / "meshes" / "bunny.ply";
  if (!fs::is_regular_file(bunny)) {
    std::fprintf(stderr, "bench_dense_stage: reference data missing: %s\n", bunny.c_str());
    return 1;
  }
  fs::remove_all(scan);
  sfm_test::SimScanOptions options;
  options.shots = shots;
  options.width = width;
  options.object = sim::ObjectKind::kBunny;
  options.bunny_ply = bunny;
  options.ground_truth = true;
  sfm_test::write_sim_scan(scan, options);

  std::ostringstream log;
  pipeline::CalibrateCommand calibrate;
  calibrate.input = scan;
  calibrate.ground_truth = scan / "truth_par.txt";
  calibrate.calibration = scan / "turntable.calibration.json";
  if (pipeline::run_calibrate(calibrate, log, std::cerr) != 0) return 1;
  pipeline::ReconstructCommand reconstruct;
  reconstruct.input = scan;
  reconstruct.calibration = calibrate.calibration;
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  if (pipeline::run_reconstruct(reconstruct, log, std::cerr) != 0) {
    std::cerr << log.str();
    return 1;
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cpu = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;

  const nlohmann::json metrics =
      nlohmann::json::parse(std::ifstream(scan / "reconstruction" / "metrics.json"));
  const nlohmann::json& dense = metrics.at("dense");
  const double dense_s = dense.at("total_seconds").get<double>();
  std::printf("dense_stage_views=%d\ndense_stage_capture_width=%d\n", shots, width);
  std::printf("dense_stage_image_size=%d\n", reconstruct.dense_image_size);
  std::printf("sparse_stage_seconds=%.1f\n", metrics.at("total_seconds").get<double>());
  std::printf("dense_stage_seconds=%.1f\n", dense_s);
  std::printf("dense_stage_seconds_per_view=%.2f\n", dense_s / shots);
  for (const nlohmann::json& stage : dense.at("stages")) {
    std::printf("dense_stage_%s_seconds=%.1f\n", stage.at("name").get<std::string>().c_str(),
                stage.at("seconds").get<double>());
  }
  if (dense.contains("mvs")) {
    std::printf("mvs_seconds_per_view=%.2f\nmvs_target_seconds_per_view=5\n",
                dense["mvs"].at("seconds_per_view").get<double>());
  }
  std::printf("fused_points=%zu\n", dense.at("fused_points").get<size_t>());
  std::printf("reconstruct_wall_seconds=%.1f\nreconstruct_cpu_seconds_this_process=%.1f\n", wall,
              cpu);
  if (metrics.contains("ground_truth")) {
    const nlohmann::json& truth = metrics["ground_truth"];
    std::printf("fscore=%.3f\nprecision=%.3f\nrecall=%.3f\nfar_points=%zu\n",
                truth.at("fscore").get<double>(), truth.at("precision").get<double>(),
                truth.at("recall").get<double>(), truth.at("far_points").get<size_t>());
  }
  std::printf("load_average=%.2f\n", load_average());
  return 0;
}
