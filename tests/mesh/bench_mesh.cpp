// bench-mesh: the mesh stage on the 80-shot bunny's cloud, and the same cloud through PCL's
// Poisson alone and through COLMAP's `poisson_mesher` (its defaults, and untrimmed), side by side:
// seconds, F-score against the true mesh at 1 % of its diagonal, watertight or not. The scan
// (640x480, calibrated from the true ring) and its dense stage are made first and not timed; the
// mesh stage is timed as `scanhost reconstruct` runs it, files included. Prints name=value lines.
//
//   bench_mesh [SHOTS [DIR]]   (80, /tmp/bench-mesh)
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cloud/ply.h"
#include "colmap/model.h"
#include "colmap/runner.h"
#include "evaluation/cloud_accuracy.h"
#include "evaluation/ground_truth_accuracy.h"
#include "mesh/mesh_export.h"
#include "mesh/poisson.h"
#include "mesh/topology.h"
#include "pipeline/mesh_stage.h"
#include "pipeline/reconstruction.h"
#include "sim_scan_writer.h"

namespace fs = std::filesystem;

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

pipeline::PlatterFrame frame_of(const nlohmann::json& j) {
  pipeline::PlatterFrame frame;
  for (int i = 0; i < 3; ++i) {
    frame.origin[i] = j.at("origin")[i].get<float>();
    for (int k = 0; k < 3; ++k) frame.rotation(i, k) = j.at("rotation")[i][k].get<float>();
  }
  frame.unit_mm = j.at("unit_mm").get<float>();
  return frame;
}

struct Judged {
  double fscore = 0;
  bool watertight = false;
  size_t triangles = 0;
};

// `mesh` (in the model's frame) against the true mesh.
Judged judge(cloud::TriangleMesh mesh, const evaluation::GroundTruthFit& fit,
             const evaluation::ScanGroundTruth& truth) {
  Judged judged;
  const cloud::TriangleMesh welded = mesh::welded(mesh);
  judged.watertight = mesh::topology(welded).watertight();
  judged.triangles = welded.triangles.size();
  for (Eigen::Vector3f& v : mesh.vertices) v = fit.alignment.apply(v.cast<double>()).cast<float>();
  judged.fscore =
      evaluation::measure_accuracy(evaluation::sample_surface(mesh, 100000, 7), truth.mesh).fscore;
  return judged;
}

void print(const char* name, double seconds, const Judged& judged) {
  std::printf("%s_seconds=%.2f\n%s_fscore=%.3f\n%s_watertight=%s\n%s_triangles=%zu\n", name,
              seconds, name, judged.fscore, name, judged.watertight ? "yes" : "no", name,
              judged.triangles);
}

}  // namespace

int main(int argc, char** argv) {
  const int shots = argc > 1 ? std::stoi(argv[1]) : 80;
  const fs::path scan = argc > 2 ? fs::path(argv[2]) : fs::temp_directory_path() / "bench-mesh";
  const fs::path bunny = fs::path(SCANNER_PROJECT_DATA_DIR) / "meshes" / "bunny.ply";
  if (!fs::is_regular_file(bunny)) {
    std::fprintf(stderr, "bench_mesh: reference data missing: %s\n", bunny.c_str());
    return 1;
  }
  fs::remove_all(scan);
  sfm_test::SimScanOptions options;
  options.shots = shots;
  options.object = sim::ObjectKind::kBunny;
  options.bunny_ply = bunny;
  options.ground_truth = true;
  sfm_test::write_sim_scan(scan, options);
  std::ostringstream log;
  pipeline::CalibrateCommand calibrate;
  calibrate.input = scan;
  calibrate.ground_truth = scan / "truth_par.txt";
  calibrate.calibration = scan / "turntable.calibration.json";
  pipeline::ReconstructCommand reconstruct;
  reconstruct.input = scan;
  reconstruct.calibration = calibrate.calibration;
  reconstruct.mesh = false;
  reconstruct.keep_workspace = true;  // the dense masks, for the visual hull
  if (pipeline::run_calibrate(calibrate, log, std::cerr) != 0 ||
      pipeline::run_reconstruct(reconstruct, log, std::cerr) != 0) {
    std::cerr << log.str();
    return 1;
  }
  const fs::path workspace = scan / "reconstruction";
  const nlohmann::json metrics = nlohmann::json::parse(std::ifstream(workspace / "metrics.json"));
  pipeline::DenseResult dense;
  dense.cloud = workspace / "cloud.ply";
  dense.frame = frame_of(metrics.at("dense").at("frame"));
  const auto truth = evaluation::read_scan_ground_truth(scan);
  const evaluation::GroundTruthFit fit =
      evaluation::fit_to_ground_truth(colmap::read_binary_model(workspace / "sparse"), *truth);

  // The stage, in the platter's frame (mm): back to the model's frame to be judged.
  auto start = std::chrono::steady_clock::now();
  const pipeline::MeshResult stage = pipeline::run_mesh_stage(dense, workspace, {});
  const double stage_s = seconds_since(start);
  cloud::TriangleMesh ours = mesh::read_mesh(stage.ply);
  for (Eigen::Vector3f& v : ours.vertices) {
    v = dense.frame->rotation.transpose() * v * dense.frame->unit_mm + dense.frame->origin;
  }
  const Judged ours_judged = judge(ours, fit, *truth);

  // PCL's Poisson alone, on the cloud as it is (no underside, no trim, no files).
  const cloud::PointCloud cloud = cloud::read_ply_cloud(dense.cloud);
  start = std::chrono::steady_clock::now();
  const mesh::PoissonResult pcl = mesh::poisson_surface(cloud, {});
  const double pcl_s = seconds_since(start);
  const Judged pcl_judged = judge(pcl.mesh, fit, *truth);

  // COLMAP's poisson_mesher at its defaults (depth 13, trim 10: on a cloud this size it may trim
  // everything away, an empty mesh), and untrimmed.
  colmap::ColmapRunner colmap(workspace, nullptr);
  const auto colmap_mesher = [&](const char* stage, const std::vector<std::string>& extra,
                                 Judged* judged) {
    const fs::path out = workspace / (std::string(stage) + ".ply");
    std::vector<std::string> args = {"--input_path", dense.cloud.string(), "--output_path",
                                     out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto begin = std::chrono::steady_clock::now();
    colmap.run(stage, "poisson_mesher", args);
    const double seconds = seconds_since(begin);
    try {
      *judged = judge(mesh::read_mesh(out, 1.0), fit, *truth);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_mesh: %s: %s\n", stage, e.what());  // empty: judged as nothing
    }
    return seconds;
  };
  Judged colmap_judged, untrimmed_judged;
  const double colmap_s = colmap_mesher("colmap_poisson_mesher", {}, &colmap_judged);
  const double untrimmed_s = colmap_mesher("colmap_poisson_mesher_untrimmed",
                                           {"--PoissonMeshing.trim", "0"}, &untrimmed_judged);

  std::printf("mesh_cloud_points=%zu\n", cloud.size());
  print("mesh_stage", stage_s, ours_judged);
  print("pcl_poisson", pcl_s, pcl_judged);
  print("colmap_poisson_mesher", colmap_s, colmap_judged);
  print("colmap_poisson_mesher_untrimmed", untrimmed_s, untrimmed_judged);
  std::printf("ratio_mesh_stage_to_colmap_seconds=%.2f\n", stage_s / untrimmed_s);
  std::printf("ratio_pcl_poisson_to_colmap_seconds=%.2f\n", pcl_s / untrimmed_s);
  // The targets: the F-score for the mesh, closed, and no slower than COLMAP's mesher
  // (untrimmed: at its defaults it may give nothing) though the stage also lays the underside,
  // trims, colours from the photographs and writes four files.
  std::printf("target_mesh_stage_fscore=0.9\nmeets_mesh_stage_fscore=%s\n",
              ours_judged.fscore >= 0.9 ? "yes" : "no");
  std::printf("target_mesh_stage_watertight=yes\nmeets_mesh_stage_watertight=%s\n",
              ours_judged.watertight ? "yes" : "no");
  std::printf(
      "target_ratio_mesh_stage_to_colmap_seconds=1\nmeets_ratio_mesh_stage_to_colmap_seconds=%s\n",
      stage_s <= colmap_s ? "yes" : "no");
  return 0;
}
