// The turntable bundle adjustment on synthetic scans with known answers (no COLMAP): points on an
// object round the axis, seen from a camera on a ring at known true angles that differ from the
// commanded ones by the drive's spread, one shot slipped, pixel noise; the start off in focal
// length and tilt as a mapper's ring or a profile leaves it. Also the tracks it is fed, and the
// DLT triangulation under it.
#include <gtest/gtest.h>

#include <random>

#include "geometry/triangulation.h"
#include "sfm/tracks.h"
#include "sfm/turntable_adjustment.h"
#include "sfm/turntable_poses.h"

namespace {

using sfm::AdjustmentResult;
using sfm::Track;
using sfm::TurntableCalibration;

constexpr int kShots = 36;
constexpr int kSlippedShot = 11;
constexpr double kSlipDeg = 3.0;

struct SyntheticScan {
  TurntableCalibration truth;
  std::vector<double> true_turn_deg;
  std::vector<sfm::AdjustmentShot> shots;
  std::vector<Track> tracks;
  std::vector<std::vector<Eigen::Vector2d>> keypoints;
};

Eigen::Vector2d project(const TurntableCalibration& cal, const geometry::Pose& pose,
                        const Eigen::Vector3d& point) {
  const Eigen::Vector3d c = pose.rotation * point + pose.translation;
  return {cal.camera.fx * c.x() / c.z() + cal.camera.cx,
          cal.camera.fy * c.y() / c.z() + cal.camera.cy};
}

// The profile's placement (450 mm, 120 mm up, aimed 70 mm up) with a camera tilted off it, 1500
// points on a 60 mm cylinder round the axis, each seen from the shots that face it.
SyntheticScan synthetic_scan(unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<double> spread(0, 0.03), pixel_noise(0, 0.3);
  std::uniform_real_distribution<double> uniform(0, 1);
  SyntheticScan scan;
  scanfolder::CameraIntrinsics camera;
  camera.width = 1280;
  camera.height = 960;
  camera.fx = camera.fy = 1400;
  camera.cx = 652;
  camera.cy = 471;
  scan.truth = sfm::nominal_turntable({450, 120, 70, 1400, 1280}, camera, -1);
  scan.truth.rotation_at_zero =
      Eigen::AngleAxisd(0.02, Eigen::Vector3d(0.3, 1, 0.2).normalized()).toRotationMatrix() *
      scan.truth.rotation_at_zero;
  for (int i = 0; i < kShots; ++i) {
    const double commanded = 360.0 * i / kShots;
    scan.shots.push_back({commanded, false});
    scan.true_turn_deg.push_back(-commanded + spread(random) + (i == kSlippedShot ? kSlipDeg : 0));
  }
  scan.keypoints.resize(kShots);
  for (int p = 0; p < 1500; ++p) {
    const double angle = 2 * M_PI * uniform(random);
    const double radius = 60 * (0.8 + 0.2 * uniform(random));
    const Eigen::Vector3d point(radius * std::cos(angle), radius * std::sin(angle),
                                -60 + 100 * uniform(random));
    Track track;
    for (int i = 0; i < kShots; ++i) {
      const geometry::Pose pose = scan.truth.pose_at_turn(scan.true_turn_deg[i]);
      const Eigen::Vector3d towards_camera = (pose.center() - point).normalized();
      const Eigen::Vector3d outward(std::cos(angle), std::sin(angle), 0);
      if (towards_camera.dot(outward) < 0.3) continue;  // the far side hides it
      const Eigen::Vector2d noise(pixel_noise(random), pixel_noise(random));
      track.push_back({static_cast<size_t>(i), static_cast<uint32_t>(scan.keypoints[i].size())});
      scan.keypoints[i].push_back(project(scan.truth, pose, point) + noise);
    }
    if (track.size() >= 2) scan.tracks.push_back(track);
  }
  return scan;
}

// Where a ring fit leaves the turntable: focal length 3 % off, the camera tilted by half a degree.
TurntableCalibration rough_start(const TurntableCalibration& truth) {
  TurntableCalibration start = truth;
  start.camera.fx = start.camera.fy = truth.camera.fx * 1.03;
  start.camera.model = "SIMPLE_RADIAL";
  start.rotation_at_zero =
      Eigen::AngleAxisd(0.5 * M_PI / 180, Eigen::Vector3d::UnitX()).toRotationMatrix() *
      truth.rotation_at_zero;
  return start;
}

TEST(TurntableAdjustment, RecoversTheTrueAnglesTheFocalLengthAndTheSlippedShot) {
  const SyntheticScan scan = synthetic_scan(7);
  sfm::AdjustmentOptions options;
  options.angle_sigma_deg = 0.05;
  const AdjustmentResult result = sfm::adjust_turntable(rough_start(scan.truth), scan.shots,
                                                        scan.tracks, scan.keypoints, options);
  double worst = 0;
  for (int i = 0; i < kShots; ++i) {
    worst = std::max(worst, std::abs(result.turn_deg[i] - scan.true_turn_deg[i]));
  }
  // The prior (0.05°) pulls each angle a little towards its commanded one (0.03° off, 1 sigma).
  EXPECT_LT(worst, 0.03) << "degrees from the true angle";
  ASSERT_EQ(result.slipped.size(), 1u);
  EXPECT_EQ(result.slipped[0].shot, static_cast<size_t>(kSlippedShot));
  EXPECT_NEAR(result.slipped[0].offset_deg, kSlipDeg, 0.05);
  EXPECT_NEAR(result.angle_error_deg[kSlippedShot], kSlipDeg, 0.1);
  EXPECT_NEAR(result.calibration.camera.fx, scan.truth.camera.fx, 0.005 * scan.truth.camera.fx);
  EXPECT_LT(geometry::rotation_angle_deg(result.calibration.rotation_at_zero,
                                         scan.truth.rotation_at_zero),
            0.02);
  EXPECT_NEAR(result.rms_error_px, 0.3 * std::sqrt(2.0), 0.1);
  EXPECT_GT(result.points.size(), 0.95 * scan.tracks.size());
  size_t observations = 0;
  for (const Track& track : scan.tracks) observations += track.size();
  EXPECT_EQ(result.observations, observations);
}

TEST(TurntableAdjustment, TheSameInputGivesTheSamePoses) {
  const SyntheticScan scan = synthetic_scan(8);
  sfm::AdjustmentOptions options;
  options.threads = 2;
  const TurntableCalibration start = rough_start(scan.truth);
  const AdjustmentResult a =
      sfm::adjust_turntable(start, scan.shots, scan.tracks, scan.keypoints, options);
  const AdjustmentResult b =
      sfm::adjust_turntable(start, scan.shots, scan.tracks, scan.keypoints, options);
  for (int i = 0; i < kShots; ++i) {
    const geometry::Pose pa = a.pose(i, false), pb = b.pose(i, false);
    EXPECT_LT((pa.center() - pb.center()).norm(), 1e-6 * start.radius) << i;
    EXPECT_LT(geometry::rotation_angle_deg(pa.rotation, pb.rotation), 1e-6) << i;
  }
}

TEST(TurntableAdjustment, FromTheNominalPlacementTheRightTurningSenseFitsAndTheWrongOneIsRefused) {
  const SyntheticScan scan = synthetic_scan(9);
  sfm::AdjustmentOptions options;
  options.rough_start = true;
  scanfolder::CameraIntrinsics camera = scan.truth.camera;
  camera.model = "SIMPLE_RADIAL";
  camera.cx = camera.width / 2.0;
  camera.cy = camera.height / 2.0;
  const sfm::NominalTurntable nominal{452, 118, 70, 1400, 1280};  // a few mm off, as built
  const AdjustmentResult right =
      sfm::adjust_turntable(sfm::nominal_turntable(nominal, camera, -1), scan.shots, scan.tracks,
                            scan.keypoints, options);
  for (int i = 0; i < kShots; ++i) {
    EXPECT_NEAR(right.turn_deg[i], scan.true_turn_deg[i], 0.03) << "shot " << i;
  }
  EXPECT_NEAR(right.calibration.camera.fx, scan.truth.camera.fx, 0.03 * scan.truth.camera.fx);
  // The other sense fits a mirror image (the depth reversal of a nearly affine camera): its focal
  // length runs off, and the start is refused after its first round.
  try {
    sfm::adjust_turntable(sfm::nominal_turntable(nominal, camera, 1), scan.shots, scan.tracks,
                          scan.keypoints, options);
    FAIL() << "the wrong turning sense was adjusted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("focal length ran"), std::string::npos) << e.what();
  }
}

TEST(TurntableAdjustment, TooFewMatchesAreRefusedWithAReason) {
  SyntheticScan scan = synthetic_scan(10);
  scan.tracks.resize(5);
  try {
    sfm::adjust_turntable(scan.truth, scan.shots, scan.tracks, scan.keypoints, {});
    FAIL() << "five tracks posed a scan";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("fitted"), std::string::npos) << e.what();
  }
}

TEST(Tracks, MatchesChainAcrossPairsAndAConflictDropsTheChain) {
  sfm::PairMatches matches;
  matches[{0, 1}] = {{5, 7}, {6, 8}};
  matches[{1, 2}] = {{7, 3}, {8, 4}};
  matches[{0, 2}] = {{6, 9}};  // shot 2's keypoints 4 and 9 would both be shot 0's 6
  matches[{3, 4}] = {{1, 1}};
  const std::vector<Track> tracks = sfm::build_tracks(matches);
  ASSERT_EQ(tracks.size(), 2u);
  ASSERT_EQ(tracks[0].size(), 3u);
  EXPECT_EQ(tracks[0][0].shot, 0u);
  EXPECT_EQ(tracks[0][0].keypoint, 5u);
  EXPECT_EQ(tracks[0][2].shot, 2u);
  EXPECT_EQ(tracks[0][2].keypoint, 3u);
  EXPECT_EQ(tracks[1][0].shot, 3u);
}

TEST(Triangulation, TheDltPointOfExactRaysIsThePoint) {
  const Eigen::Vector3d point(10, -20, 30);
  std::vector<geometry::Pose> poses;
  std::vector<Eigen::Vector2d> rays;
  for (double x : {-50.0, 0.0, 80.0}) {
    const geometry::Pose pose =
        geometry::Pose::from_center(Eigen::Matrix3d::Identity(), Eigen::Vector3d(x, 5, -400));
    const Eigen::Vector3d c = pose.rotation * point + pose.translation;
    poses.push_back(pose);
    rays.emplace_back(c.x() / c.z(), c.y() / c.z());
  }
  const std::optional<Eigen::Vector3d> got = geometry::triangulate(poses, rays);
  ASSERT_TRUE(got);
  EXPECT_LT((*got - point).norm(), 1e-9);
  EXPECT_FALSE(geometry::triangulate({poses[0]}, {rays[0]}));
  std::vector<Eigen::Vector3d> centers;
  for (const geometry::Pose& p : poses) centers.push_back(p.center());
  // Between the outer two: atan(60 / 430) + atan(70 / 430) in the plane y = 5, 17.2°.
  EXPECT_NEAR(geometry::largest_ray_angle_deg(point, centers), 17.2, 0.1);
}

}  // namespace
