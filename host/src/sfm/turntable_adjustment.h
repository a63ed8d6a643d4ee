// The turntable bundle adjustment: a scan's shots share one camera and one rotation axis, and
// the stepper knows each shot's angle to a fraction of a degree, so the adjustment (Ceres) moves
// only what the turntable leaves free: the intrinsics, the camera's orientation to the axis, each
// shot's angle (held near its commanded angle by a prior) and the tracks' points. Six free
// parameters a shot, as COLMAP's mapper has, let each camera drift off the ring.
//
// The frame is the calibration's (sfm/turntable_calibration.h): z the axis, the camera centre at
// (radius, 0, height) at angle 0. Those two lengths fix the scale and the origin along the axis
// and stay as given; a rotation of the whole about z is held by the angles' priors.
//
// Rounds: triangulate every track at the current poses (views off by more than the round's
// threshold left out), adjust, and again with a tighter threshold. After each round a shot whose
// own best angle (points held) is further than `slip_deg` from its commanded angle has slipped:
// its prior is dropped and it is posed where its images put it, and it is named.
#pragma once

#include <Eigen/Core>

#include <vector>

#include "geometry/pose.h"
#include "sfm/tracks.h"
#include "sfm/turntable_calibration.h"

namespace sfm {

struct AdjustmentShot {
  double commanded_deg = 0;
  bool upside_down = false;
};

struct AdjustmentOptions {
  double angle_sigma_deg = 0.1;  // the prior on each shot's angle about its commanded one
  double slip_deg = 0.5;         // a shot measured further off has slipped
  bool refine_intrinsics = true;
  // The principal point trades against the camera's turn about its own vertical almost exactly
  // on a turntable (Middlebury's temple: 25 px and 0.9° off when freed); it is held as given.
  bool refine_principal_point = false;
  // The start is the profile's nominal placement, not a fit: a first round with a wide
  // threshold lets the points form before the poses are judged.
  bool rough_start = false;
  int threads = 1;
};

struct AdjustedPoint {
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
  size_t track = 0;           // index into the tracks given
  std::vector<size_t> views;  // indices into that track of the views that fit it
  double rms_error_px = 0;    // over those views
};

struct AdjustmentResult {
  // The adjusted turntable: intrinsics and orientation(s) at zero refined, radius and height as
  // given, the ring figures from the adjusted angles.
  TurntableCalibration calibration;
  std::vector<double> turn_deg;         // each shot's angle about the axis
  std::vector<double> angle_error_deg;  // turn_deg - angle_sign * commanded
  struct Slip {
    size_t shot = 0;
    double offset_deg = 0;  // its adjusted angle's offset from its commanded one
  };
  std::vector<Slip> slipped;  // shots posed without their prior, in the order found
  std::vector<AdjustedPoint> points;
  size_t observations = 0;
  double rms_error_px = 0;
  struct Round {
    double threshold_px = 0;  // views further off their point were left out
    size_t points = 0;
    int iterations = 0;  // Ceres's
    double seconds = 0;
  };
  std::vector<Round> rounds;
  double seconds = 0;
  double angle_sigma_deg = 0, slip_deg = 0;  // the options it ran with

  geometry::Pose pose(size_t shot, bool upside_down) const {
    return calibration.pose_at_turn(turn_deg[shot], upside_down);
  }
};

// Adjusts from `start` (its camera, rotation(s) at zero, radius, height and angle sign).
// `keypoints[shot]` are that shot's keypoints in pixels, which the tracks index. Throws
// std::runtime_error when too few points fit to pose the shots (the message says how many) or
// the focal length runs off (more than a factor 2: a start the wrong way round).
AdjustmentResult adjust_turntable(const TurntableCalibration& start,
                                  const std::vector<AdjustmentShot>& shots,
                                  const std::vector<Track>& tracks,
                                  const std::vector<std::vector<Eigen::Vector2d>>& keypoints,
                                  const AdjustmentOptions& options);

}  // namespace sfm
