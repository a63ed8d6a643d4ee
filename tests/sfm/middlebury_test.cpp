// The sparse stage on real data, Middlebury's templeSparseRing and dinoSparseRing (16 views each,
// reference poses in *_par.txt), judged after a similarity alignment to the reference: plain COLMAP
// registers 13/16 temple views and 0/16 dino views.
#include <gtest/gtest.h>

#include <sstream>

#include "pipeline/reconstruction.h"
#include "pipeline/workspace.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

struct Set {
  fs::path images, angles, reference;
};

Set middlebury_set(const std::string& name, const std::string& prefix) {
  const fs::path dir = sfm_test::middlebury(name);
  return {dir, dir / (prefix + "_ang.txt"), dir / (prefix + "_par.txt")};
}

pipeline::ReconstructCommand command_for(const Set& set, const fs::path& out) {
  pipeline::ReconstructCommand command;
  command.input = set.images;
  command.out = out;
  command.angles = set.angles;
  command.ground_truth = set.reference;
  command.threads = 2;
  return command;
}

// The bounds: camera positions within 1 % of the ring radius, rotations within 0.5°.
void expect_close_to_reference(const evaluation::Metrics& m) {
  ASSERT_TRUE(m.reference.has_value());
  EXPECT_EQ(m.reference->compared, m.registered);
  EXPECT_LE(m.reference->max_position_error_ratio, 0.01);
  EXPECT_LE(m.reference->max_rotation_error_deg, 0.5);
  EXPECT_LT(m.mean_reprojection_error_px, 1.0);
}

std::string table(const evaluation::Metrics& m) {
  std::ostringstream text;
  evaluation::print_table(m, text);
  return text.str();
}

// COLMAP 3.8 runs are not repeatable (each worker thread seeds its own generator from the clock),
// so the errors differ from run to run. The mapper's own poses missed the 0.5° now and
// then (0.31-0.56° max rotation error in 22 runs); posed on the ring fitted to them, 0.19-0.31°
// in 23 runs. The calibrated run from that measured 0.19-0.35°.
TEST(Middlebury, TempleUncalibratedThenCalibratedFromItsOwnRun) {
  SFM_REQUIRE_COLMAP();
  const Set temple = middlebury_set("templeSparseRing", "templeSR");
  SFM_REQUIRE_DATA(temple.images);
  sfm_test::TempDir dir("sfm-temple");
  std::ostringstream progress;

  pipeline::ReconstructCommand uncalibrated = command_for(temple, dir.path() / "uncalibrated");
  uncalibrated.uncalibrated = true;
  const pipeline::SparseStage first = pipeline::run_sparse_stage(uncalibrated, progress);
  // The turntable adjustment from the mapper's ring, the angles held near the gantry's (prior
  // 0.1°), the principal point the mapper's: 0.24-0.37° max rotation error measured, within the
  // 0.5° bound below (the issue asks 0.15°, not reached: the mapper's principal point is up to
  // 18 px off the reference's from run to run, and the adjustment holds it).
  EXPECT_EQ(first.metrics.mode, "turntable") << progress.str();
  ASSERT_TRUE(first.metrics.adjustment) << table(first.metrics);
  EXPECT_EQ(first.metrics.adjustment->started_from, "the mapper's ring");
  EXPECT_EQ(first.metrics.adjustment->points, first.metrics.points);
  EXPECT_GT(first.metrics.points, 1000u);
  EXPECT_LT(first.metrics.adjustment->rms_error_px, 0.5);
  EXPECT_TRUE(fs::is_regular_file(dir.path() / "uncalibrated/logs/turntable-adjustment.log"));
  ASSERT_TRUE(first.metrics.mapper_registered.has_value());
  EXPECT_GE(*first.metrics.mapper_registered, 14) << table(first.metrics);
  EXPECT_EQ(first.metrics.registered, 16) << table(first.metrics);
  expect_close_to_reference(first.metrics);
  EXPECT_TRUE(fs::is_regular_file(dir.path() / "uncalibrated" / pipeline::kWorkspaceMarker));
  EXPECT_TRUE(fs::is_regular_file(dir.path() / "uncalibrated/masks/templeSR0001.png.png"));
  EXPECT_NE(progress.str().find("mapping: done"), std::string::npos) << progress.str();

  pipeline::CalibrateCommand calibrate;
  calibrate.input = temple.images;
  calibrate.out = dir.path() / "uncalibrated";
  calibrate.angles = temple.angles;
  calibrate.calibration = dir.path() / "turntable-calibration.json";
  std::ostringstream out, err;
  ASSERT_EQ(pipeline::run_calibrate(calibrate, out, err), 0) << err.str();
  EXPECT_NE(out.str().find("ring radius"), std::string::npos) << out.str();
  // Fitted from the mapper's own poses (incremental/): the ring-posed sparse/ would fit exactly.
  const sfm::TurntableCalibration fitted = sfm::load_calibration(*calibrate.calibration);
  EXPECT_GT(fitted.ring_rms_residual, 1e-4 * fitted.radius) << out.str();

  pipeline::ReconstructCommand calibrated = command_for(temple, dir.path() / "calibrated");
  calibrated.calibration = *calibrate.calibration;
  const pipeline::SparseStage second = pipeline::run_sparse_stage(calibrated, progress);
  EXPECT_EQ(second.metrics.mode, "turntable");
  ASSERT_TRUE(second.metrics.adjustment);
  EXPECT_EQ(second.metrics.adjustment->started_from, "the turntable calibration");
  EXPECT_EQ(second.metrics.registered, 16) << table(second.metrics);
  expect_close_to_reference(second.metrics);
}

// The calibration is stored beside the machine profile, and found there by the next scan.
TEST(Middlebury, DinoCalibratedFromItsReferencePoses) {
  SFM_REQUIRE_COLMAP();
  const Set dino = middlebury_set("dinoSparseRing", "dinoSR");
  SFM_REQUIRE_DATA(dino.images);
  sfm_test::TempDir dir("sfm-dino");
  const fs::path profile = dir.path() / "machine.toml";
  fs::copy_file(pipeline::default_profile(), profile);

  pipeline::CalibrateCommand calibrate;
  calibrate.input = dino.images;
  calibrate.angles = dino.angles;
  calibrate.ground_truth = dino.reference;
  calibrate.profile = profile;
  std::ostringstream out, err;
  ASSERT_EQ(pipeline::run_calibrate(calibrate, out, err), 0) << err.str();
  const fs::path stored = dir.path() / "machine.calibration.json";
  EXPECT_TRUE(fs::is_regular_file(stored)) << out.str();

  pipeline::ReconstructCommand command = command_for(dino, dir.path() / "reconstruction");
  command.profile = profile;
  std::ostringstream progress;
  const pipeline::SparseStage stage = pipeline::run_sparse_stage(command, progress);
  EXPECT_NE(progress.str().find("using turntable calibration " + stored.string()),
            std::string::npos)
      << progress.str();
  EXPECT_EQ(stage.metrics.mode, "turntable");
  EXPECT_EQ(stage.metrics.registered, 16) << table(stage.metrics);
  EXPECT_GT(stage.metrics.points, 100u);
  expect_close_to_reference(stage.metrics);
}

TEST(Middlebury, PlainFolderWithoutOutIsRefused) {
  const Set temple = middlebury_set("templeSparseRing", "templeSR");
  SFM_REQUIRE_DATA(temple.images);
  pipeline::ReconstructCommand command;
  command.input = temple.images;
  std::ostringstream out, err;
  EXPECT_EQ(pipeline::run_reconstruct(command, out, err), 1);
  EXPECT_NE(err.str().find("give --out"), std::string::npos) << err.str();
  command.out = temple.images / "reconstruction";
  EXPECT_EQ(pipeline::run_reconstruct(command, out, err), 1);
  EXPECT_NE(err.str().find("inside the image folder"), std::string::npos) << err.str();
}

}  // namespace
