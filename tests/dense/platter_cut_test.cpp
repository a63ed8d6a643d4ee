// The platter cut on a crooked platter (issue: "cut it by the turntable's own geometry"): the bunny
// at 24 shots, 640x480, on a platter tilted 1 degree on its axis (it wobbles as it turns),
// reconstructed uncalibrated as a user's quick scan is. It must leave at most 0.1 % of its cleaned
// points beyond 5 tau of the true mesh and none below the true, tilted top, and keep the object's
// foot: its recall within 0.01 of the same cleanup after a cut at the true plane. The cases are
// parameters so that the other scans join this one: the vase at 16 shots, a printed platter
// and an object a tenth of the platter's width do not meet these bounds yet.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

#include "cloud/clean.h"
#include "cloud/ply.h"
#include "colmap/model.h"
#include "evaluation/ground_truth_accuracy.h"
#include "pipeline/reconstruction.h"
#include "sim_scan_writer.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

struct PlatterCase {
  std::string name;
  sim::ObjectKind object;
  int shots;
  float object_scale = 1;
  float tilt_deg = 0;
  bool printed = false;
  bool calibrated = false;  // posed from a calibration, as `scanhost calibrate` once per machine
};

std::ostream& operator<<(std::ostream& out, const PlatterCase& c) {
  return out << c.name;
}

class PlatterCut : public testing::TestWithParam<PlatterCase> {};

TEST_P(PlatterCut, LeavesNoPlatterAndKeepsTheFoot) {
  SFM_REQUIRE_COLMAP();
  const PlatterCase& c = GetParam();
  if (c.object == sim::ObjectKind::kBunny && !fs::is_regular_file(sfm_test::bunny_mesh())) {
    GTEST_SKIP() << "reference data missing: " << sfm_test::bunny_mesh();
  }
  const fs::path scan = fs::temp_directory_path() / ("platter-cut-" + c.name);
  fs::remove_all(scan);
  sfm_test::SimScanOptions options;
  options.shots = c.shots;
  options.width = 640;
  options.object = c.object;
  options.bunny_ply = sfm_test::bunny_mesh();
  options.object_scale = c.object_scale;
  options.platter_tilt_deg = c.tilt_deg;
  options.printed_platter = c.printed;
  options.ground_truth = true;
  sfm_test::write_sim_scan(scan, options);

  std::ostringstream out, err;
  pipeline::ReconstructCommand reconstruct;
  reconstruct.input = scan;
  reconstruct.uncalibrated = !c.calibrated;
  if (c.calibrated) {
    pipeline::CalibrateCommand calibrate;
    calibrate.input = scan;
    calibrate.ground_truth = scan / "truth_par.txt";
    calibrate.calibration = reconstruct.calibration = scan / "turntable.calibration.json";
    ASSERT_EQ(pipeline::run_calibrate(calibrate, out, err), 0) << err.str();
  }
  reconstruct.keep_workspace = true;  // the fused cloud, for the cut at the true plane
  ASSERT_EQ(pipeline::run_reconstruct(reconstruct, out, err), 0) << out.str() << err.str();
  const fs::path workspace = scan / "reconstruction";
  const nlohmann::json metrics = nlohmann::json::parse(std::ifstream(workspace / "metrics.json"));
  const nlohmann::json& platter = metrics["dense"]["platter"];
  ASSERT_TRUE(platter.is_object()) << out.str();
  EXPECT_TRUE(platter["refined"].get<bool>()) << platter.dump();
  EXPECT_LE(metrics["ground_truth"]["far_ratio"].get<double>(), 1e-3) << out.str();

  // In the platter frame (mm) the top is the plane through 0 with normal Rx(tilt) z.
  const auto truth = evaluation::read_scan_ground_truth(scan);
  ASSERT_TRUE(truth);
  const colmap::Model model = colmap::read_binary_model(workspace / "sparse");
  const evaluation::GroundTruthFit fit = evaluation::fit_to_ground_truth(model, *truth);
  const Eigen::Vector3d top_normal =
      Eigen::AngleAxisd(c.tilt_deg * M_PI / 180, Eigen::Vector3d::UnitX()) *
      Eigen::Vector3d::UnitZ();
  const auto in_platter_frame = [&](const fs::path& ply) {
    std::vector<Eigen::Vector3f> points;
    for (const Eigen::Vector3f& p : cloud::read_ply_cloud(ply).points) {
      points.push_back(fit.alignment.apply(p.cast<double>()).cast<float>());
    }
    return points;
  };
  const std::vector<Eigen::Vector3f> cleaned = in_platter_frame(workspace / "cloud.ply");
  size_t below = 0;
  for (const Eigen::Vector3f& p : cleaned) below += top_normal.dot(p.cast<double>()) < -0.5;
  EXPECT_EQ(below, 0u) << out.str();

  // The same cleanup after a cut at the true plane (and the platter's rim): what the foot's recall
  // would be had the cut known the truth.
  cloud::PointCloud true_cut;
  const double rim_mm = sim::SceneOptions().platter_diameter_mm / 2 + 2;
  for (const Eigen::Vector3f& p : in_platter_frame(workspace / "dense" / "fused.ply")) {
    if (top_normal.dot(p.cast<double>()) > 1.0 && p.head<2>().norm() < rim_mm) {
      true_cut.points.push_back(p);
    }
  }
  const pipeline::ReconstructCommand defaults;
  cloud::CleanOptions clean;
  clean.dbscan_options.eps = defaults.dbscan_eps;
  clean.dbscan_options.min_points = defaults.dbscan_min_points;
  cloud::CleanReport report;
  const cloud::PointCloud reference_cloud = cloud::clean(true_cut, clean, &report);
  const evaluation::CloudAccuracy ours = evaluation::measure_accuracy(cleaned, truth->mesh);
  const evaluation::CloudAccuracy reference =
      evaluation::measure_accuracy(reference_cloud.points, truth->mesh);
  EXPECT_GE(ours.recall, reference.recall - 0.01)
      << "the foot is kept: recall " << ours.recall << " against " << reference.recall
      << " with the true plane";
  std::cout << c.name << ": far " << ours.far_ratio << ", recall " << ours.recall << " ("
            << reference.recall << " at the true plane), F " << ours.fscore << "\n";
}

INSTANTIATE_TEST_SUITE_P(Objects, PlatterCut,
                         testing::Values(PlatterCase{"bunny-24-tilted-1deg",
                                                     sim::ObjectKind::kBunny, 24, 1, 1}),
                         [](const testing::TestParamInfo<PlatterCase>& info) {
                           std::string name = info.param.name;
                           for (char& ch : name) {
                             if (ch == '-') ch = '_';
                           }
                           return name;
                         });

}  // namespace
