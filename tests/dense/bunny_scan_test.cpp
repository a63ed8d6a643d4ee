// The dense accuracy test: the simulator's textured bunny, a ring of 36 still shots at
// 640x480 (tests/sfm/sim_scan_writer.h, with groundtruth/ as `scanhost scan --sim` writes it),
// reconstructed by `scanhost reconstruct` (sparse, dense, cleanup) and judged against the true
// mesh in the platter frame: F-score at τ = 1 % of the bounding-box diagonal >= 0.8, and no
// background left after DBSCAN. The scan is calibrated from the true ring (as `scanhost calibrate`
// once per machine, then every scan is posed from its commanded angles): this judges the dense
// stage, not the uncalibrated mapper's ~1° angle errors (tests/sfm/sim_scan_test.cpp).
//
// And a user's quick scan, uncalibrated, 24 shots at 640x480: the platter, cut by the turntable's
// geometry, leaves the cloud entirely (it used to stay, nearly half the cloud, when a guess at the
// platter's plane found it no wider than the bunny).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "browser_check.h"
#include "cloud/ply.h"
#include "colmap/model.h"
#include "evaluation/cloud_accuracy.h"
#include "evaluation/ground_truth_accuracy.h"
#include "mesh/mesh_export.h"
#include "mesh/topology.h"
#include "mesh/visual_hull.h"
#include "mesh_truth.h"
#include "pipeline/reconstruction.h"
#include "sim_scan_writer.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;
constexpr int kShots = 36;

// A still ring of `shots` of the bunny at 640x480 with its groundtruth/, in the temporary folder
// `name`: left in place after the run for inspection (cloud.ply, metrics.json), replaced by the
// next.
fs::path write_bunny_scan(const std::string& name, int shots) {
  const fs::path scan = fs::temp_directory_path() / name;
  fs::remove_all(scan);
  sfm_test::SimScanOptions options;
  options.shots = shots;
  options.width = 640;
  options.object = sim::ObjectKind::kBunny;
  options.bunny_ply = sfm_test::bunny_mesh();
  options.ground_truth = true;
  sfm_test::write_sim_scan(scan, options);
  return scan;
}

TEST(DenseBunny, CloudMatchesTheTrueMeshAtOnePercentOfItsDiagonal) {
  SFM_REQUIRE_COLMAP();
  if (!fs::is_regular_file(sfm_test::bunny_mesh())) {
    GTEST_SKIP() << "reference data missing: " << sfm_test::bunny_mesh();
  }
  const fs::path scan = write_bunny_scan("dense-bunny-scan", kShots);

  std::ostringstream out, err;
  ASSERT_EQ(dense_test::reconstruct_calibrated(scan, out, err), 0) << out.str() << err.str();
  const nlohmann::json metrics =
      nlohmann::json::parse(std::ifstream(scan / "reconstruction" / "metrics.json"));
  ASSERT_TRUE(metrics.contains("ground_truth")) << out.str();
  const nlohmann::json& truth = metrics["ground_truth"];
  EXPECT_EQ(truth["aligned_cameras"].get<int>(), kShots) << out.str();
  EXPECT_NEAR(truth["tau"].get<double>(), 0.01 * truth["diagonal"].get<double>(), 1e-9);
  EXPECT_GE(truth["fscore"].get<double>(), 0.8) << out.str();
  // The backdrop, table and platter are gone: at most 0.05 % of the points lie beyond 5 τ of the
  // bunny (a stray point or two of ~20,000; what is left of a backdrop or a platter is hundreds).
  // Measured 0 and 1 such points (dense runs are not repeatable: COLMAP's sparse points differ).
  EXPECT_LE(truth["far_ratio"].get<double>(), 5e-4) << out.str();
  std::cout << out.str().substr(out.str().rfind("dense ("));

  // The mesh (issue: "a watertight, coloured mesh in millimetres"), on by default: closed, one
  // part, in the platter's frame, against the true mesh once mapped into the truth's frame.
  const nlohmann::json& mesh = metrics["mesh"];
  ASSERT_TRUE(mesh.is_object()) << out.str();
  EXPECT_EQ(mesh["units"], "mm");
  EXPECT_TRUE(mesh["watertight"].get<bool>()) << mesh.dump();
  EXPECT_EQ(mesh["components"].get<int>(), 1) << mesh.dump();
  EXPECT_EQ(mesh["hull_views"].get<int>(), kShots) << "every view's dense mask judged the hull";
  EXPECT_FALSE(mesh["trim_undone"].get<bool>()) << mesh.dump();
  // Coloured from the photographs but for the underside, which no view sees.
  EXPECT_GT(mesh["colored_from_views"].get<double>(), 0.8 * mesh["vertices"].get<double>());
  const cloud::TriangleMesh print = ::mesh::read_mesh(mesh["files"]["stl"].get<std::string>());
  const ::mesh::Topology closed = ::mesh::topology(print);
  EXPECT_TRUE(closed.watertight()) << "the STL as written";
  const auto scan_truth = evaluation::read_scan_ground_truth(scan);
  ASSERT_TRUE(scan_truth);
  const cloud::TriangleMesh in_truth = dense_test::mesh_in_truth_frame(scan);
  const evaluation::CloudAccuracy surface = evaluation::measure_accuracy(
      evaluation::sample_surface(in_truth, 100000, 7), scan_truth->mesh);
  const double true_volume =
      ::mesh::topology(::mesh::with_holes_closed(scan_truth->mesh, nullptr)).volume;
  const double hausdorff95 = evaluation::symmetric_hausdorff(in_truth, scan_truth->mesh, 0.95);
  std::cout << "mesh: F " << surface.fscore << " (precision " << surface.precision << ", recall "
            << surface.recall << "), Hausdorff 95th percentile " << hausdorff95 / surface.diagonal
            << " of the diagonal, volume " << closed.volume << " mm3 against " << true_volume
            << "\n";
  // No vertex outside the true visual hull (the true mesh drawn in each true camera), beyond the
  // margin the stage's own hull allows its masks: 1 % of the image's diagonal, in two views.
  const ::mesh::HullOptions hull;
  const std::vector<bool> outside = dense_test::outside_true_hull(
      in_truth.vertices, scan, int(std::lround(hull.margin_fraction * std::hypot(640.0, 480.0))),
      hull.min_views);
  EXPECT_EQ(std::count(outside.begin(), outside.end(), true), 0);
  // The bounds: F-score >= 0.9 at 1 % of the diagonal, the volume within 3 % (of the true
  // mesh's with its holes closed: the Stanford bunny's base is open), the symmetric Hausdorff
  // distance's 95th percentile within 2 % of the diagonal.
  EXPECT_GE(surface.fscore, 0.9);
  EXPECT_NEAR(closed.volume, true_volume, 0.03 * true_volume);
  EXPECT_LE(hausdorff95, 0.02 * surface.diagonal);
}

TEST(DenseBunny, AQuickUncalibratedScanLeavesNoPlatter) {
  SFM_REQUIRE_COLMAP();
  if (!fs::is_regular_file(sfm_test::bunny_mesh())) {
    GTEST_SKIP() << "reference data missing: " << sfm_test::bunny_mesh();
  }
  const fs::path scan = write_bunny_scan("dense-bunny-quick-scan", 24);

  std::ostringstream out, err;
  pipeline::ReconstructCommand reconstruct;
  reconstruct.input = scan;
  reconstruct.uncalibrated = true;
  ASSERT_EQ(pipeline::run_reconstruct(reconstruct, out, err), 0) << out.str() << err.str();
  const nlohmann::json metrics =
      nlohmann::json::parse(std::ifstream(scan / "reconstruction" / "metrics.json"));
  const nlohmann::json& platter = metrics["dense"]["platter"];
  ASSERT_TRUE(platter.is_object()) << out.str();
  EXPECT_TRUE(platter["refined"].get<bool>()) << platter.dump();
  EXPECT_GT(platter["removed_below"].get<size_t>(), 1000u) << platter.dump();
  // The bound: at most 0.1 % of the cleaned points beyond 5 τ of the true mesh.
  EXPECT_LE(metrics["ground_truth"]["far_ratio"].get<double>(), 1e-3) << out.str();

  // No point below the platter's top: in the platter frame (mm) the top is z = 0; the alignment
  // of the camera centres is good to a small fraction of a millimetre.
  const auto truth = evaluation::read_scan_ground_truth(scan);
  ASSERT_TRUE(truth);
  const evaluation::GroundTruthFit fit = evaluation::fit_to_ground_truth(
      colmap::read_binary_model(scan / "reconstruction" / "sparse"), *truth);
  size_t below = 0;
  for (const Eigen::Vector3f& p :
       cloud::read_ply_cloud(scan / "reconstruction" / "cloud.ply").points) {
    below += fit.alignment.apply(p.cast<double>()).z() < -0.5;
  }
  EXPECT_EQ(below, 0u) << out.str();
  std::cout << out.str().substr(out.str().rfind("dense ("));

  // Its report (issue: "headless Chromium opens the report of a small simulator scan"): offline,
  // the viewer draws the whole cloud, the web mesh and every camera, and is not blank; each plot
  // has one point per shot or a bar per step.
  const fs::path html = scan / "reconstruction" / "report.html";
  ASSERT_NE(out.str().find("report: " + html.string()), std::string::npos) << out.str();
  EXPECT_TRUE(fs::is_regular_file(scan / "reconstruction" / "spin.webp"));
  if (const auto missing = report_test::browser_missing()) {
    std::cout << "report not opened: " << *missing << '\n';
    return;
  }
  const report_test::OpenedReport page = report_test::open_in_chromium(html);
  report_test::expect_sound_page(page);
  const nlohmann::json& t = page.selftest;
  EXPECT_TRUE(t["webgl"].get<bool>());
  EXPECT_EQ(t["spin"], true) << "the spin.webp poster did not decode";
  EXPECT_EQ(t["cloudKind"], "dense");
  EXPECT_EQ(t["points"], metrics["dense"]["cleanup"].back()["points_after"]);
  EXPECT_EQ(t["meshTriangles"], metrics["mesh"]["web_triangles"]);
  EXPECT_EQ(t["views"], metrics["registered_images"]);
  EXPECT_EQ(t["thumbnails"], 24);
  // The ring's angle of each shot (this scan was written without a board: no reported angles).
  EXPECT_EQ(t["plots"]["plot-angles"]["count"], 24);
  EXPECT_EQ(t["plots"]["plot-ring"]["count"], metrics["registered_images"]);
  EXPECT_EQ(t["plots"]["plot-funnel"]["count"], 1 + metrics["dense"]["cleanup"].size());
  EXPECT_GT(report_test::viewer_variance(page), 20.0) << "the 3D view looks blank";
  // In a narrow window (headless Chromium's narrowest, 500 px, near a phone's) nothing sticks
  // out sideways: the plots, the table and the sheet reflow.
  const nlohmann::json phone = report_test::selftest_at_width(html, 500);
  EXPECT_EQ(phone["errors"], nlohmann::json::array()) << phone.dump();
  EXPECT_LE(phone["pageWidth"].get<int>(), phone["windowWidth"].get<int>()) << phone.dump();
}

}  // namespace
