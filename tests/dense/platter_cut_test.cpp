// The platter cut's test body (platter_cut_case.h says what it holds; the cases are instantiated
// in platter_cut_ci.cpp and platter_matrix.cpp).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include "cloud/clean.h"
#include "cloud/ply.h"
#include "colmap/model.h"
#include "evaluation/ground_truth_accuracy.h"
#include "pipeline/reconstruction.h"
#include "platter_cut_case.h"
#include "sim_scan_writer.h"
#include "test_support.h"

namespace platter_test {
namespace {

namespace fs = std::filesystem;

// A plane in the truth-aligned frame: height(p) = normal . p - offset.
struct Plane {
  Eigen::Vector3d normal;
  double offset = 0;
  double height(const Eigen::Vector3f& p) const { return normal.dot(p.cast<double>()) - offset; }
};

// The platter's top as the reconstruction has it: the least-squares plane of the fused points
// between the object's foot (its true mesh's widest point in its lowest 5 mm, plus 10 mm) and the
// rim, within 8 mm of the true top, refitted twice to those within 3 spreads.
std::optional<Plane> reconstructed_top(const std::vector<Eigen::Vector3f>& fused,
                                       const evaluation::ScanGroundTruth& truth, float tilt_deg) {
  Plane plane{
      Eigen::AngleAxisd(tilt_deg * M_PI / 180, Eigen::Vector3d::UnitX()) * Eigen::Vector3d::UnitZ(),
      0};
  float foot_mm = 0;
  for (const Eigen::Vector3f& v : truth.mesh.vertices) {
    if (plane.height(v) < 5) foot_mm = std::max(foot_mm, v.head<2>().norm());
  }
  const float rim_mm = sim::SceneOptions().platter_diameter_mm / 2 - 5;
  double reach = 8;
  for (int pass = 0; pass < 3; ++pass) {
    std::vector<Eigen::Vector3d> near;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3f& p : fused) {
      const float r = p.head<2>().norm();
      if (r < foot_mm + 10 || r > rim_mm || std::abs(plane.height(p)) > reach) continue;
      near.push_back(p.cast<double>());
      mean += near.back();
    }
    if (near.size() < 50) return std::nullopt;
    mean /= static_cast<double>(near.size());
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    for (const Eigen::Vector3d& p : near) scatter += (p - mean) * (p - mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
    Eigen::Vector3d normal = eigen.eigenvectors().col(0);
    if (normal.z() < 0) normal = -normal;
    plane = {normal, normal.dot(mean)};
    reach = 3 * std::sqrt(eigen.eigenvalues()(0) / static_cast<double>(near.size()));
  }
  return plane;
}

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
  options.width = c.width;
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
  reconstruct.dense_image_size = c.dense_size;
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

  // The truth-aligned frame (mm): the similarity fitted on the cameras misses the reconstruction's
  // own platter by a few millimetres on a quick uncalibrated scan, more than the foot's bound, so
  // the reference plane is the reconstruction's true top: fitted to the fused points over the
  // platter beyond the object's foot (truth knows where that is), near the true, tilted top.
  const auto truth = evaluation::read_scan_ground_truth(scan);
  ASSERT_TRUE(truth);
  const colmap::Model model = colmap::read_binary_model(workspace / "sparse");
  const evaluation::GroundTruthFit fit = evaluation::fit_to_ground_truth(model, *truth);
  const auto in_platter_frame = [&](const fs::path& ply) {
    std::vector<Eigen::Vector3f> points;
    for (const Eigen::Vector3f& p : cloud::read_ply_cloud(ply).points) {
      points.push_back(fit.alignment.apply(p.cast<double>()).cast<float>());
    }
    return points;
  };
  const std::vector<Eigen::Vector3f> fused = in_platter_frame(workspace / "dense" / "fused.ply");
  const std::optional<Plane> top = reconstructed_top(fused, *truth, c.tilt_deg);
  ASSERT_TRUE(top) << "too few fused points on the platter beyond the object's foot";

  const std::vector<Eigen::Vector3f> cleaned = in_platter_frame(workspace / "cloud.ply");
  size_t below = 0;
  double lowest_mm = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3f& p : cleaned) {
    below += top->height(p) < -0.5;
    lowest_mm = std::min(lowest_mm, top->height(p));
  }
  EXPECT_EQ(below, 0u) << out.str();

  // The same cleanup after a cut 1 mm above that plane (and at the platter's rim): what the
  // foot's recall would be had the cut known where the platter is.
  cloud::PointCloud true_cut;
  const double rim_mm = sim::SceneOptions().platter_diameter_mm / 2 + 2;
  for (const Eigen::Vector3f& p : fused) {
    if (top->height(p) > 1.0 && p.head<2>().norm() < rim_mm) true_cut.points.push_back(p);
  }
  // DBSCAN with the reconstruction's own radius, in mm: an automatic one would follow the cut's
  // few points of difference, and on a fragmented cloud (16 shots) keep another cluster.
  cloud::CleanOptions clean;
  clean.dbscan_options.eps =
      static_cast<float>(metrics["dense"]["eps"].get<double>() * fit.alignment.scale);
  clean.dbscan_options.min_points = pipeline::ReconstructCommand().dbscan_min_points;
  cloud::CleanReport report;
  const cloud::PointCloud reference_cloud = cloud::clean(true_cut, clean, &report);
  const evaluation::CloudAccuracy ours = evaluation::measure_accuracy(cleaned, truth->mesh);
  const evaluation::CloudAccuracy reference =
      evaluation::measure_accuracy(reference_cloud.points, truth->mesh);
  EXPECT_GE(ours.recall, reference.recall - 0.01)
      << "the foot is kept: recall " << ours.recall << " against " << reference.recall
      << " with the true plane";
  std::cout << c.name << ": far " << ours.far_ratio << " of " << cleaned.size() << ", recall "
            << ours.recall << " (" << reference.recall << " at the true plane), F " << ours.fscore
            << "; lowest point " << lowest_mm << " mm above the top (" << top->offset
            << " mm from the truth's); " << platter.dump() << "\n";
}

}  // namespace
}  // namespace platter_test
