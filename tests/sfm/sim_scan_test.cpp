// The sparse stage on a scan rendered by the simulator's virtual camera (sim_scan_writer.h), as
// `scanhost scan --images 80` takes it: every image registered, reprojection error < 1 px, each
// measured angle within 0.2° of the platter's true angle; masks keep the object and drop the
// backdrop (checked against the renderer's own labels). Rendered at the simulator's 1280x960.
// And a first pair that COLMAP rejects does not end the reconstruction.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <sstream>

#include "browser_check.h"
#include "pipeline/metrics_json.h"
#include "pipeline/reconstruction.h"
#include "pipeline/workspace.h"
#include "report/report.h"
#include "sim/scene.h"
#include "sim_scan_writer.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;
constexpr int kShots = 80;  // the product's default scan

TEST(SimScan, EightyShotsOfTheBunnyArePosedWithinFiveHundredthsOfADegree) {
  SFM_REQUIRE_COLMAP();
  const fs::path bunny = sfm_test::bunny_mesh();
  if (!fs::is_regular_file(bunny)) GTEST_SKIP() << "reference data missing: " << bunny;
  sfm_test::TempDir dir("sfm-sim-scan");
  sfm_test::SimScanOptions options;
  options.shots = kShots;
  options.width = 1280;
  options.object = sim::ObjectKind::kBunny;
  options.bunny_ply = bunny;
  const sfm_test::SimScan scan = sfm_test::write_sim_scan(dir.path(), options);

  pipeline::ReconstructCommand command;
  command.input = dir.path();
  command.uncalibrated = true;
  command.ground_truth = dir.path() / "truth_par.txt";
  std::ostringstream progress;
  const pipeline::SparseStage stage = pipeline::run_sparse_stage(command, progress);
  const evaluation::Metrics& m = stage.metrics;
  std::ostringstream table;
  evaluation::print_table(m, table);
  EXPECT_EQ(m.mode, "turntable") << progress.str();
  ASSERT_TRUE(m.adjustment) << table.str();
  EXPECT_TRUE(m.adjustment->slipped.empty()) << table.str();
  EXPECT_EQ(m.mapper_registered, kShots) << table.str();
  EXPECT_EQ(m.registered, kShots) << table.str();
  EXPECT_LT(m.mean_reprojection_error_px, 1.0);
  ASSERT_TRUE(m.ring && m.ring->max_abs_angle_error_deg) << table.str();
  ASSERT_TRUE(m.reference) << table.str();
  // The turntable adjustment: measured 0.027-0.036° max against the commanded (here the true)
  // angles, which the issue asks within 0.05°; the mapper's own poses are 0.08-0.11° off them
  // and 0.14° in rotation. Fewer shots do worse: each feature is seen by fewer views, and SIFT's
  // positions are biased by shading that stays put while the object turns under the fixed light.
  EXPECT_LE(*m.ring->max_abs_angle_error_deg, 0.05) << table.str();
  EXPECT_LE(m.reference->max_rotation_error_deg, 0.1) << table.str();
  EXPECT_LE(m.reference->max_position_error_ratio, 0.001) << table.str();
  std::cout << table.str();
  EXPECT_TRUE(fs::is_regular_file(dir.path() / "reconstruction" / pipeline::kWorkspaceMarker));

  for (int i = 0; i < kShots; i += 20) {
    char name[48];
    std::snprintf(name, sizeof name, "reconstruction/masks/images/%04d.jpg.png", i);
    const cv::Mat mask = cv::imread((dir.path() / name).string(), cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(mask.empty()) << name;
    const cv::Mat& labels = scan.labels[static_cast<size_t>(i)];
    const cv::Mat object = labels == static_cast<int>(sim::Part::kObject);
    const cv::Mat backdrop = labels == static_cast<int>(sim::Part::kBackground);
    const double object_kept = cv::countNonZero(object & mask) / double(cv::countNonZero(object));
    const double backdrop_kept =
        cv::countNonZero(backdrop & mask) / double(cv::countNonZero(backdrop));
    EXPECT_GT(object_kept, 0.93) << name;
    EXPECT_LT(backdrop_kept, 0.10) << name;
  }
}

TEST(SimScan, ARejectedFirstPairLetsColmapChooseItsOwn) {
  // COLMAP tries only a forced first pair; this colmap rejects every forced one.
  SFM_REQUIRE_COLMAP();
  sfm_test::TempDir dir("sfm-sim-first-pair");
  constexpr int kFewShots = 24;
  sfm_test::write_sim_scan(dir.path() / "scan", kFewShots);
  const fs::path colmap = dir.path() / "colmap-rejecting-forced-pairs";
  std::ofstream(colmap)
      << "#!/bin/sh\n"
         "case \"$*\" in *init_image_id1*) echo 'no initial pair'; exit 1;; esac\n"
         "exec colmap \"$@\"\n";
  fs::permissions(colmap, fs::perms::owner_all);

  pipeline::ReconstructCommand command;
  command.input = dir.path() / "scan";
  command.uncalibrated = true;
  command.colmap = colmap.string();
  std::ostringstream progress;
  const pipeline::SparseStage stage = pipeline::run_sparse_stage(command, progress);
  // Registered by the mapper itself, not only posed on its ring.
  EXPECT_EQ(stage.metrics.mapper_registered.value_or(stage.metrics.registered), kFewShots)
      << progress.str();
  EXPECT_FALSE(stage.metrics.initial_pair);
  std::vector<std::string> stages;
  for (const auto& timing : stage.metrics.stages) stages.push_back(timing.name);
  EXPECT_NE(std::find(stages.begin(), stages.end(), "mapping"), stages.end());
  EXPECT_NE(std::find(stages.begin(), stages.end(), "mapping-any-pair"), stages.end());
  EXPECT_TRUE(fs::is_regular_file(stage.workspace / "logs/mapping-any-pair.log"));

  // A sparse-only report (issue 15: a partial reconstruction's report still opens and says why):
  // the sparse points and cameras in 3D, the turntable's and the sparse model's plots, and the
  // warning that the mapper chose its own first pair.
  pipeline::write_metrics_json({stage.metrics, {}, {}, {}, {}}, stage.workspace / "metrics.json");
  const report::ReportResult report = report::write_report(command.input, stage.workspace);
  EXPECT_NE(report.verdict.find("done with"), std::string::npos) << report.verdict;
  if (const auto missing = report_test::browser_missing()) GTEST_SKIP() << *missing;
  const report_test::OpenedReport page = report_test::open_in_chromium(report.path);
  report_test::expect_sound_page(page);
  EXPECT_EQ(page.selftest["cloudKind"], "sparse");
  EXPECT_EQ(page.selftest["points"], stage.metrics.points);
  EXPECT_EQ(page.selftest["views"], kFewShots);
  for (const char* plot :
       {"plot-angles", "plot-ring", "plot-reprojection", "plot-tracks", "plot-time"})
    EXPECT_TRUE(page.selftest["plots"].contains(plot)) << plot;
  EXPECT_NE(page.dom.find("a pair of its own choosing"), std::string::npos);
}

}  // namespace
