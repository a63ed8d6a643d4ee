// Turntable geometry without COLMAP: pair lists, angle lists, scan folders, the ring fit, the
// turntable calibration (fitted from synthetic poses, stored, reloaded, used to pose again) and
// when a mapper's poses are put on their ring.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include "geometry/alignment.h"
#include "geometry/ring_fit.h"
#include "pipeline/reconstruction.h"
#include "scanfolder/angle_list.h"
#include "scanfolder/scan_input.h"
#include "sfm/pairs.h"
#include "sfm/sparse_reconstruction.h"
#include "sfm/turntable_calibration.h"
#include "test_support.h"

namespace {

using sfm::IndexPair;

TEST(TurntablePairs, NeighboursOnEachSideAndTheLoopCloses) {
  const std::vector<IndexPair> pairs = sfm::turntable_pairs(sfm::evenly_spaced_angles(8), 2);
  const std::set<IndexPair> got(pairs.begin(), pairs.end());
  EXPECT_EQ(pairs.size(), 16u);  // 8 shots x 2 steps, each pair once
  EXPECT_EQ(got.size(), pairs.size());
  EXPECT_TRUE(got.count({0, 1}) && got.count({0, 2}) && got.count({5, 7}));
  EXPECT_TRUE(got.count({0, 7}) && got.count({0, 6}) && got.count({1, 7}));  // loop closure
  EXPECT_FALSE(got.count({0, 3}));
  EXPECT_FALSE(got.count({0, 4}));
}

TEST(TurntablePairs, FollowRingOrderNotCaptureOrder) {
  // Shots taken out of order (Middlebury's rings): neighbours are by angle.
  const std::vector<double> angles = {0, 180, 90, 270, 45};
  const std::vector<IndexPair> pairs = sfm::turntable_pairs(angles, 1);
  const std::set<IndexPair> got(pairs.begin(), pairs.end());
  const std::set<IndexPair> want = {{0, 4}, {2, 4}, {1, 2}, {1, 3}, {0, 3}};
  EXPECT_EQ(got, want);
}

TEST(TurntablePairs, InitialPairIsWellApartAndNotDegenerate) {
  const std::vector<double> angles = {0, 10, 30, 50};
  std::map<IndexPair, colmap::VerifiedPair> verified;
  verified[{0, 1}] = {900, 2};  // too close in angle
  verified[{0, 2}] = {400, 2};
  verified[{1, 3}] = {500, 4};  // planar: no depth
  verified[{1, 2}] = {300, 2};
  const auto chosen = sfm::choose_initial_pair(angles, verified, 15, 60);
  ASSERT_TRUE(chosen.has_value());
  EXPECT_EQ(*chosen, IndexPair(0, 2));
  EXPECT_FALSE(sfm::choose_initial_pair(angles, verified, 100, 120).has_value());
}

TEST(TurntablePairs, WidestGapRoundTheTurn) {
  EXPECT_DOUBLE_EQ(sfm::widest_gap_deg({0, 90, 180, 270}), 90);
  EXPECT_DOUBLE_EQ(sfm::widest_gap_deg({350, 10, 30}), 320);
  EXPECT_DOUBLE_EQ(sfm::widest_gap_deg({-170, 170, 0}), 170);
  EXPECT_DOUBLE_EQ(sfm::widest_gap_deg({42}), 360);
}

TEST(AngleList, ReadsBothFormsAndRejectsBadLines) {
  const auto entries = scanfolder::parse_angle_list(
      "# name angle\na.jpg 12.5\nb.jpg,30\n-14.5 22.5 c.png\n10 90 d.png\n", "list");
  ASSERT_EQ(entries.size(), 4u);
  EXPECT_EQ(entries[0].name, "a.jpg");
  EXPECT_DOUBLE_EQ(entries[0].angle_deg, 12.5);
  EXPECT_DOUBLE_EQ(entries[1].angle_deg, 30);
  EXPECT_DOUBLE_EQ(entries[2].angle_deg, 22.5);
  EXPECT_FALSE(entries[2].upside_down);
  EXPECT_DOUBLE_EQ(entries[3].angle_deg, 270);  // positive latitude: lon + 180, upside down
  EXPECT_TRUE(entries[3].upside_down);
  EXPECT_THROW(scanfolder::parse_angle_list("a.jpg twelve\n", "list"), std::runtime_error);
  EXPECT_THROW(scanfolder::parse_angle_list("a.jpg 1\na.jpg 2\n", "list"), std::runtime_error);
  EXPECT_THROW(scanfolder::parse_angle_list("# nothing\n", "list"), std::runtime_error);
}

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

TEST(ScanFolder, ReadsManifestJournalAndBackground) {
  sfm_test::TempDir dir("sfm-scan-folder");
  const auto& root = dir.path();
  write_file(root / "scan.json",
             R"({"format": 1, "images": 2, "camera": {"model": "PINHOLE", "width": 64,
                 "height": 48, "fx": 70, "fy": 71, "cx": 32, "cy": 24}})");
  write_file(root / "journal.jsonl",
             "{\"index\": 0, \"file\": \"images/0000.jpg\", \"commanded_deg\": 0.0, "
             "\"reported_deg\": 0.05}\n\n"
             "{\"index\": 1, \"file\": \"images/0001.jpg\", \"commanded_deg\": 180.0}\n");
  const std::string jpeg_markers = "\xFF\xD8 only the markers a reader checks \xFF\xD9";
  write_file(root / "images/0000.jpg", jpeg_markers);
  write_file(root / "images/0001.jpg", jpeg_markers);
  write_file(root / "background.jpg", jpeg_markers);
  const scanfolder::ScanInput input = scanfolder::open_input(root);
  EXPECT_TRUE(input.is_scan_folder);
  ASSERT_EQ(input.shots.size(), 2u);
  EXPECT_EQ(input.shots[1].name, "images/0001.jpg");
  EXPECT_EQ(*input.shots[1].commanded_deg, 180.0);
  EXPECT_EQ(*input.shots[0].reported_deg, 0.05);
  EXPECT_TRUE(input.has_angles());
  ASSERT_TRUE(input.camera.has_value());
  EXPECT_EQ(input.camera->fy, 71);
  EXPECT_EQ(input.background, root / "background.jpg");

  write_file(root / "journal.jsonl", "{\"index\": 0, \"file\": \"../elsewhere.jpg\"}\n");
  EXPECT_THROW(scanfolder::open_input(root), std::runtime_error);
  write_file(root / "journal.jsonl",
             "{\"index\": 0, \"file\": \"images/0009.jpg\", \"commanded_deg\": 0}\n");
  try {
    scanfolder::open_input(root);
    FAIL() << "a missing image was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("0009.jpg is missing"), std::string::npos) << e.what();
  }
}

TEST(ScanFolder, PlainFolderTakesAnglesFromAList) {
  sfm_test::TempDir dir("sfm-plain-folder");
  for (const char* name : {"b.png", "a.png", "notes.txt"}) write_file(dir.path() / name, "x");
  scanfolder::ScanInput input = scanfolder::open_input(dir.path());
  EXPECT_FALSE(input.is_scan_folder);
  ASSERT_EQ(input.shots.size(), 2u);
  EXPECT_EQ(input.shots[0].name, "a.png");
  EXPECT_FALSE(input.has_angles());
  scanfolder::apply_angles(input, scanfolder::parse_angle_list("a.png 0\nb.png 90\n", "list"));
  EXPECT_TRUE(input.has_angles());
  EXPECT_THROW(scanfolder::apply_angles(input, scanfolder::parse_angle_list("a.png 0\n", "l")),
               std::runtime_error);
}

// The synthetic ring's frame in the world: tilted and shifted.
Eigen::Matrix3d tilt() {
  return Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 0).normalized()).toRotationMatrix();
}

// Poses of a camera on a tilted ring looking at its centre, at -angle about the ring's axis (the
// object turns by +angle).
std::vector<geometry::Pose> ring_poses(const std::vector<double>& angles, double radius,
                                       double height) {
  const Eigen::Vector3d offset(0.4, -0.2, 1.0);
  std::vector<geometry::Pose> poses;
  for (double a : angles) {
    const double r = a * M_PI / 180;
    const Eigen::Vector3d c(radius * std::cos(-r), radius * std::sin(-r), height);
    const Eigen::Vector3d z = (-c).normalized();
    const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
    Eigen::Matrix3d rotation;  // rows: camera axes in the world
    rotation.row(0) = x;
    rotation.row(1) = z.cross(x);
    rotation.row(2) = z;
    poses.push_back(
        geometry::Pose::from_center(rotation * tilt().transpose(), tilt() * c + offset));
  }
  return poses;
}

TEST(RingFit, RecoversRadiusDirectionAndAngleErrors) {
  const std::vector<double> angles = {0, 22.5, 70, 130, 200, 250, 300};
  std::vector<Eigen::Vector3d> centers;
  for (const geometry::Pose& p : ring_poses(angles, 5.0, 1.0)) centers.push_back(p.center());
  std::vector<double> commanded = angles;
  commanded[3] += 0.5;  // one shot commanded half a degree off
  const geometry::RingFit fit = geometry::fit_ring(centers, commanded);
  EXPECT_NEAR(fit.radius, 5.0, 1e-9);
  EXPECT_LT(fit.rms_residual, 1e-9);
  // The camera turns by -commanded about the ring's axis: the fitted axis, signed by the turning
  // direction, is the opposite of it.
  EXPECT_NEAR((fit.angle_sign * fit.axis).dot(tilt() * Eigen::Vector3d::UnitZ()), -1.0, 1e-9);
  EXPECT_NEAR(fit.max_abs_angle_error_deg, 0.5 * 6 / 7, 1e-6);  // offset absorbs 1/7 of it
  EXPECT_THROW(geometry::fit_ring({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}), std::invalid_argument);
}

TEST(TurntableCalibration, PosesFromAnglesMatchTheRingItWasFittedFrom) {
  const std::vector<double> angles = {0, 40, 95, 150, 210, 260, 320};
  const std::vector<geometry::Pose> truth = ring_poses(angles, 5.0, 1.5);
  scanfolder::CameraIntrinsics camera;
  camera.width = 640;
  camera.height = 480;
  camera.fx = camera.fy = 800;
  camera.cx = 320;
  camera.cy = 240;
  const sfm::TurntableCalibration cal =
      sfm::calibrate_turntable(truth, angles, std::vector<bool>(angles.size(), false),
                               {0.4, -0.2, 1.0}, camera, "synthetic");
  EXPECT_NEAR(cal.radius, 5.0, 1e-9);
  EXPECT_NEAR(cal.height, 1.5, 1e-9);

  sfm_test::TempDir dir("sfm-calibration");
  sfm::save_calibration(cal, dir.path() / "cal.json");
  const sfm::TurntableCalibration loaded = sfm::load_calibration(dir.path() / "cal.json");
  // Poses at new angles, compared with the truth after a similarity (the frames differ).
  const std::vector<double> fresh = {10, 77, 133, 181, 243, 299, 351};
  std::vector<geometry::Pose> posed;
  for (double a : fresh) posed.push_back(loaded.pose_at(a));
  const geometry::PoseErrors errors = geometry::compare_poses(posed, ring_poses(fresh, 5.0, 1.5));
  EXPECT_NEAR(errors.alignment.scale, 1.0, 1e-9);
  EXPECT_LT(errors.max_position_error, 1e-9);
  EXPECT_LT(errors.max_rotation_error_deg, 1e-6);

  std::ofstream(dir.path() / "bad.json") << R"({"format": 1, "camera": {}})";
  EXPECT_THROW(sfm::load_calibration(dir.path() / "bad.json"), std::runtime_error);
}

TEST(TurntableCalibration, UpsideDownShotsKeepTheirOwnOrientation) {
  // Middlebury's upper views: the object turned over, seen as a roll of the camera plus a small
  // tilt that a plain 180° roll would miss.
  const std::vector<double> angles = {0, 50, 100, 150, 200, 250, 300, 330};
  std::vector<geometry::Pose> poses = ring_poses(angles, 4.0, 1.0);
  std::vector<bool> flipped(angles.size(), false);
  const Eigen::Matrix3d roll_and_tilt =
      Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitX()) * Eigen::Vector3d(-1, -1, 1).asDiagonal();
  for (size_t i = 4; i < angles.size(); ++i) {
    flipped[i] = true;
    poses[i] = geometry::Pose::from_center(roll_and_tilt * poses[i].rotation, poses[i].center());
  }
  scanfolder::CameraIntrinsics camera;
  camera.width = camera.height = 100;
  camera.fx = camera.fy = 100;
  const sfm::TurntableCalibration cal =
      sfm::calibrate_turntable(poses, angles, flipped, {0.4, -0.2, 1.0}, camera, "synthetic");
  ASSERT_TRUE(cal.upside_down_at_zero.has_value());
  std::vector<geometry::Pose> posed;
  for (size_t i = 0; i < angles.size(); ++i) posed.push_back(cal.pose_at(angles[i], flipped[i]));
  const geometry::PoseErrors errors = geometry::compare_poses(posed, poses);
  EXPECT_LT(errors.max_position_error, 1e-9);
  EXPECT_LT(errors.max_rotation_error_deg, 1e-6);
}

// A mapper's model on a ring at its commanded angles: the model and the scan it came from.
struct MappedScan {
  scanfolder::ScanInput input;
  colmap::Model model;
};

MappedScan mapped_scan(const std::vector<double>& angles) {
  MappedScan scan;
  colmap::Camera camera;
  camera.id = 1;
  camera.width = 640;
  camera.height = 480;
  camera.params = {800, 800, 320, 240};
  scan.model.cameras[1] = camera;
  const std::vector<geometry::Pose> poses = ring_poses(angles, 5.0, 1.5);
  for (size_t i = 0; i < angles.size(); ++i) {
    scanfolder::Shot shot;
    shot.index = static_cast<int>(i);
    shot.name = std::to_string(i) + ".jpg";
    shot.commanded_deg = angles[i];
    scan.input.shots.push_back(shot);
    colmap::Image image;
    image.id = static_cast<uint32_t>(i + 1);
    image.camera_id = 1;
    image.name = shot.name;
    image.rotation = Eigen::Quaterniond(poses[i].rotation);
    image.translation = poses[i].translation;
    scan.model.images[image.id] = image;
  }
  return scan;
}

TEST(RingPoses, AMappedRingIsUsedAndASlippedShotKeepsTheMappersPoses) {
  std::string said;
  sfm::ReconstructOptions options;
  options.progress = [&said](const std::string& line) { said += line + '\n'; };
  MappedScan scan = mapped_scan({0, 45, 90, 135, 180, 225, 270, 315});
  const auto ring = sfm::ring_for_poses(scan.input, scan.model, options);
  ASSERT_TRUE(ring.has_value()) << said;
  EXPECT_NEAR(ring->radius, 5.0, 1e-9);
  EXPECT_LT(ring->max_abs_angle_error_deg, 1e-6);
  EXPECT_NE(said.find("8 of 8 shots registered"), std::string::npos) << said;
  EXPECT_NE(said.find("every shot posed on the ring"), std::string::npos) << said;

  // The images put shot 3 two degrees from where the turntable was told to go: it slipped.
  scan.input.shots[3].commanded_deg = 137;
  said.clear();
  EXPECT_FALSE(sfm::ring_for_poses(scan.input, scan.model, options).has_value());
  EXPECT_NE(said.find("not a turntable ring, the mapper's poses are kept"), std::string::npos)
      << said;

  scan.input.shots[3].commanded_deg = 135;
  options.ring_poses = false;  // --mapper-poses
  EXPECT_FALSE(sfm::ring_for_poses(scan.input, scan.model, options).has_value());
  options.ring_poses = true;
  scan.input.shots[3].commanded_deg.reset();  // a plain folder without angles
  EXPECT_FALSE(sfm::ring_for_poses(scan.input, scan.model, options).has_value());
}

TEST(RingPoses, ShotsWithinLessThanHalfATurnPoseNoOthers) {
  std::string said;
  sfm::ReconstructOptions options;
  options.progress = [&said](const std::string& line) { said += line + '\n'; };
  const std::vector<double> angles = {0, 40, 80, 120, 160, 200, 240, 280, 320};
  MappedScan scan = mapped_scan(angles);
  for (uint32_t id = 6; id <= 9; ++id) scan.model.images.erase(id);  // 0-160° registered
  EXPECT_FALSE(sfm::ring_for_poses(scan.input, scan.model, options).has_value());
  EXPECT_NE(said.find("ring: the registered shots leave 200° of the turn without one"),
            std::string::npos)
      << said;

  MappedScan wider = mapped_scan(angles);
  for (uint32_t id = 7; id <= 9; ++id) wider.model.images.erase(id);  // 0-200°: a 160° gap
  said.clear();
  EXPECT_TRUE(sfm::ring_for_poses(wider.input, wider.model, options).has_value()) << said;
}

TEST(RingPoses, TooFewRegisteredShotsMakeNoRing) {
  std::string said;
  sfm::ReconstructOptions options;
  options.progress = [&said](const std::string& line) { said += line + '\n'; };
  MappedScan scan = mapped_scan({0, 120, 240});
  scan.model.images.erase(2);
  EXPECT_FALSE(sfm::ring_for_poses(scan.input, scan.model, options).has_value());
  EXPECT_NE(said.find("ring: none (fewer than 3 registered images"), std::string::npos) << said;
}

// The calibration lives beside the machine profile; calibrate refuses a profile that is not there.
TEST(TurntableCalibration, IsStoredBesideTheMachineProfile) {
  EXPECT_EQ(sfm::calibration_path_for_profile("/etc/scanner/turntable.toml"),
            std::filesystem::path("/etc/scanner/turntable.calibration.json"));
  EXPECT_TRUE(std::filesystem::is_regular_file(pipeline::default_profile()));
  pipeline::CalibrateCommand command;
  command.input = std::filesystem::temp_directory_path();
  command.profile = "/nonexistent/machine.toml";
  std::ostringstream out, err;
  EXPECT_EQ(pipeline::run_calibrate(command, out, err), 1);
  EXPECT_NE(err.str().find("machine profile /nonexistent/machine.toml not found"),
            std::string::npos)
      << err.str();
}

}  // namespace
