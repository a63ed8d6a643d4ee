#include "sfm/turntable_adjustment.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "geometry/ring_fit.h"
#include "geometry/triangulation.h"

namespace sfm {
namespace {

constexpr double kRadiansPerDegree = M_PI / 180.0;
// COLMAP's triangulator keeps points seen from rays at least this far apart.
constexpr double kMinRayAngleDeg = 1.5;
// The adjustment's rounds: each triangulates at the poses so far and drops views further off
// than its threshold (pixels), after a first one from a rough start (a share of the image
// diagonal, wide enough for poses from the profile's nominal geometry).
constexpr double kFirstThresholdOfDiagonal = 0.03;
constexpr double kThresholdsPx[] = {8, 4, 3, 3};
// Fewer points than this pose nothing.
constexpr size_t kMinPoints = 20;
// A focal length that moves further than this factor from its start is not this turntable's: a
// start the wrong way round fits a mirror image, whose focal length runs off towards an affine
// camera's.
constexpr double kMaxFocalChange = 2;

// The camera's parameters: SIMPLE_RADIAL f, cx, cy, k as COLMAP orders them; PINHOLE fx, fy/fx,
// cx, cy, so that the pixels' aspect is held while the focal length is adjusted (fx and fy free
// apart trade against the camera's distance: the temple's fx went from 1520 to 1380).
struct Intrinsics {
  bool radial = false;
  double p[4] = {0, 0, 0, 0};
};

Intrinsics intrinsics_of(const scanfolder::CameraIntrinsics& c) {
  if (c.model == "SIMPLE_RADIAL") return {true, {c.fx, c.cx, c.cy, c.k1}};
  if (c.model != "PINHOLE") throw std::runtime_error("camera model " + c.model + " not adjusted");
  return {false, {c.fx, c.fy / c.fx, c.cx, c.cy}};
}

void store(const Intrinsics& k, scanfolder::CameraIntrinsics& c) {
  if (k.radial) {
    c.fx = c.fy = k.p[0];
    c.cx = k.p[1];
    c.cy = k.p[2];
    c.k1 = k.p[3];
  } else {
    c.fx = k.p[0];
    c.fy = k.p[0] * k.p[1];
    c.cx = k.p[2];
    c.cy = k.p[3];
  }
}

template <typename T>
void project(bool radial, const T* k, const T* in_camera, T* pixel) {
  const T u = in_camera[0] / in_camera[2], v = in_camera[1] / in_camera[2];
  if (radial) {
    const T distortion = T(1) + k[3] * (u * u + v * v);
    pixel[0] = k[0] * distortion * u + k[1];
    pixel[1] = k[0] * distortion * v + k[2];
  } else {
    pixel[0] = k[0] * u + k[2];
    pixel[1] = k[0] * k[1] * v + k[3];
  }
}

// A pixel's ray as a normalised image point, the radial distortion undone by fixed-point
// iteration (it converges for the small k of real lenses).
Eigen::Vector2d ray_of(const Intrinsics& k, const Eigen::Vector2d& pixel) {
  if (!k.radial) return {(pixel.x() - k.p[2]) / k.p[0], (pixel.y() - k.p[3]) / (k.p[0] * k.p[1])};
  const Eigen::Vector2d distorted((pixel.x() - k.p[1]) / k.p[0], (pixel.y() - k.p[2]) / k.p[0]);
  Eigen::Vector2d ray = distorted;
  for (int i = 0; i < 20; ++i) ray = distorted / (1 + k.p[3] * ray.squaredNorm());
  return ray;
}

// One observation: the point turned back by the shot's angle (the platter's frame at angle 0),
// moved to the camera at angle 0 and projected.
struct Reprojection {
  Eigen::Vector2d observed;
  double radius = 0, height = 0;
  bool radial = false;

  template <typename T>
  bool operator()(const T* k, const T* at_zero, const T* turn_deg, const T* point,
                  T* residual) const {
    const T angle = turn_deg[0] * T(kRadiansPerDegree);
    const T c = cos(angle), s = sin(angle);
    const T local[3] = {c * point[0] + s * point[1] - T(radius), c * point[1] - s * point[0],
                        point[2] - T(height)};
    T in_camera[3];
    ceres::AngleAxisRotatePoint(at_zero, local, in_camera);
    T pixel[2];
    project(radial, k, in_camera, pixel);
    residual[0] = pixel[0] - T(observed.x());
    residual[1] = pixel[1] - T(observed.y());
    return true;
  }
};

struct AnglePrior {
  double expected_deg = 0, sigma_deg = 1;

  template <typename T>
  bool operator()(const T* turn_deg, T* residual) const {
    residual[0] = (turn_deg[0] - T(expected_deg)) / T(sigma_deg);
    return true;
  }
};

Eigen::Vector3d angle_axis_of(const Eigen::Matrix3d& rotation) {
  const Eigen::AngleAxisd aa(rotation);
  return aa.angle() * aa.axis();
}

Eigen::Matrix3d rotation_of(const Eigen::Vector3d& angle_axis) {
  const double angle = angle_axis.norm();
  if (angle < 1e-15) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, angle_axis / angle).toRotationMatrix();
}

// Everything the adjustment moves.
struct State {
  Intrinsics k;
  Eigen::Vector3d at_zero[2];  // world to camera at angle 0, angle-axis: upright, upside down
  std::vector<double> turn_deg;
};

// What the rounds share.
struct Problem {
  const TurntableCalibration& start;
  const std::vector<AdjustmentShot>& shots;
  const std::vector<Track>& tracks;
  const std::vector<std::vector<Eigen::Vector2d>>& keypoints;
  const AdjustmentOptions& options;

  Reprojection reprojection(const TrackView& view) const {
    return {keypoints[view.shot][view.keypoint], start.radius, start.height,
            start.camera.model == "SIMPLE_RADIAL"};
  }
  const Eigen::Vector3d& at_zero(const State& s, size_t shot) const {
    return s.at_zero[shots[shot].upside_down ? 1 : 0];
  }
  // As TurntableCalibration::pose_at_turn, without copying the calibration for every view of
  // every track.
  geometry::Pose pose(const State& s, size_t shot) const {
    const Eigen::Matrix3d turn =
        Eigen::AngleAxisd(s.turn_deg[shot] * kRadiansPerDegree, Eigen::Vector3d::UnitZ())
            .toRotationMatrix();
    return geometry::Pose::from_center(rotation_of(at_zero(s, shot)) * turn.transpose(),
                                       turn * Eigen::Vector3d(start.radius, 0, start.height));
  }
  // Reprojection error of `point` in a view, pixels; infinite behind the camera.
  double error_px(const State& s, const TrackView& view, const Eigen::Vector3d& point) const {
    const geometry::Pose p = pose(s, view.shot);
    if ((p.rotation * point + p.translation).z() <= 0) return INFINITY;
    double residual[2];
    reprojection(view)(s.k.p, at_zero(s, view.shot).data(), &s.turn_deg[view.shot], point.data(),
                       residual);
    return std::hypot(residual[0], residual[1]);
  }
};

struct Fitted {
  Eigen::Vector3d xyz;
  size_t track = 0;
  std::vector<size_t> views;
};

std::optional<Eigen::Vector3d> triangulate_views(const Problem& problem, const State& s,
                                                 const Track& track,
                                                 const std::vector<size_t>& views) {
  std::vector<geometry::Pose> poses;
  std::vector<Eigen::Vector2d> rays;
  for (size_t v : views) {
    poses.push_back(problem.pose(s, track[v].shot));
    rays.push_back(ray_of(s.k, problem.keypoints[track[v].shot][track[v].keypoint]));
  }
  return geometry::triangulate(poses, rays);
}

// The track's point at the current poses from the views within `threshold_px` of it.
std::optional<Fitted> fit_track(const Problem& problem, const State& s, size_t index,
                                double threshold_px) {
  const Track& track = problem.tracks[index];
  std::vector<size_t> views(track.size());
  for (size_t v = 0; v < track.size(); ++v) views[v] = v;
  // The first solution takes every view; one pass without those off it is the answer.
  for (int pass = 0; pass < 2; ++pass) {
    const std::optional<Eigen::Vector3d> xyz = triangulate_views(problem, s, track, views);
    if (!xyz) return std::nullopt;
    std::vector<size_t> kept;
    for (size_t v : views) {
      if (problem.error_px(s, track[v], *xyz) <= threshold_px) kept.push_back(v);
    }
    if (kept.size() < 2) return std::nullopt;
    if (kept.size() == views.size()) {
      std::vector<Eigen::Vector3d> centers;
      for (size_t v : kept) centers.push_back(problem.pose(s, track[v].shot).center());
      if (geometry::largest_ray_angle_deg(*xyz, centers) < kMinRayAngleDeg) return std::nullopt;
      return Fitted{*xyz, index, kept};
    }
    views = std::move(kept);
  }
  return std::nullopt;
}

ceres::Solver::Options solver_options(const AdjustmentOptions& options) {
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_SCHUR;
  solver.num_threads = std::max(1, options.threads);
  solver.max_num_iterations = 100;
  solver.function_tolerance = 1e-6;
  solver.logging_type = ceres::SILENT;
  return solver;
}

// One round's adjustment of every fitted point and the state; returns Ceres's iterations.
int adjust(const Problem& problem, State& s, std::vector<Fitted>& points,
           const std::vector<bool>& slipped, double loss_px) {
  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem ceres_problem(problem_options);
  ceres::HuberLoss loss(loss_px);
  for (Fitted& point : points) {
    for (size_t v : point.views) {
      const TrackView& view = problem.tracks[point.track][v];
      ceres_problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Reprojection, 2, 4, 3, 1, 3>(
                                         new Reprojection(problem.reprojection(view))),
                                     &loss, s.k.p,
                                     s.at_zero[problem.shots[view.shot].upside_down ? 1 : 0].data(),
                                     &s.turn_deg[view.shot], point.xyz.data());
    }
  }
  for (size_t i = 0; i < problem.shots.size(); ++i) {
    if (slipped[i]) continue;
    ceres_problem.AddResidualBlock(new ceres::AutoDiffCostFunction<AnglePrior, 1, 1>(new AnglePrior{
                                       problem.start.angle_sign * problem.shots[i].commanded_deg,
                                       problem.options.angle_sigma_deg}),
                                   nullptr, &s.turn_deg[i]);
  }
  if (!problem.options.refine_intrinsics) {
    ceres_problem.SetParameterBlockConstant(s.k.p);
  } else {
    std::vector<int> held;  // the aspect, and the principal point unless it is refined
    if (!s.k.radial) held.push_back(1);
    if (!problem.options.refine_principal_point) {
      for (int i : s.k.radial ? std::vector<int>{1, 2} : std::vector<int>{2, 3}) held.push_back(i);
    }
    if (!held.empty()) ceres_problem.SetManifold(s.k.p, new ceres::SubsetManifold(4, held));
  }
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options(problem.options), &ceres_problem, &summary);
  return static_cast<int>(summary.iterations.size());
}

// The shot's own best angle with every point and the camera held: where its images put it.
double measured_turn_deg(const Problem& problem, const State& s, size_t shot,
                         const std::vector<Fitted>& points) {
  double turn = s.turn_deg[shot];
  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem ceres_problem(problem_options);
  ceres::HuberLoss loss(kThresholdsPx[std::size(kThresholdsPx) - 1]);
  State held = s;
  std::vector<Eigen::Vector3d> xyz;
  xyz.reserve(points.size());
  for (const Fitted& point : points) {
    for (size_t v : point.views) {
      const TrackView& view = problem.tracks[point.track][v];
      if (view.shot != shot) continue;
      xyz.push_back(point.xyz);
      ceres_problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Reprojection, 2, 4, 3, 1, 3>(
                                         new Reprojection(problem.reprojection(view))),
                                     &loss, held.k.p,
                                     held.at_zero[problem.shots[shot].upside_down ? 1 : 0].data(),
                                     &turn, xyz.back().data());
    }
  }
  if (xyz.empty()) return turn;
  for (double* block : {held.k.p, held.at_zero[0].data(), held.at_zero[1].data()}) {
    if (ceres_problem.HasParameterBlock(block)) ceres_problem.SetParameterBlockConstant(block);
  }
  for (Eigen::Vector3d& point : xyz) ceres_problem.SetParameterBlockConstant(point.data());
  ceres::Solver::Options solver = solver_options(problem.options);
  solver.linear_solver_type = ceres::DENSE_QR;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &ceres_problem, &summary);
  return turn;
}

}  // namespace

AdjustmentResult adjust_turntable(const TurntableCalibration& start,
                                  const std::vector<AdjustmentShot>& shots,
                                  const std::vector<Track>& tracks,
                                  const std::vector<std::vector<Eigen::Vector2d>>& keypoints,
                                  const AdjustmentOptions& options) {
  const auto began = std::chrono::steady_clock::now();
  if (keypoints.size() != shots.size()) {
    throw std::invalid_argument("the adjustment needs one keypoint list per shot");
  }
  const Problem problem{start, shots, tracks, keypoints, options};
  State s;
  s.k = intrinsics_of(start.camera);
  s.at_zero[0] = angle_axis_of(start.rotation_at_zero);
  s.at_zero[1] = angle_axis_of(start.upside_down_at_zero ? *start.upside_down_at_zero
                                                         : Eigen::Vector3d(-1, -1, 1).asDiagonal() *
                                                               start.rotation_at_zero);
  for (const AdjustmentShot& shot : shots) {
    s.turn_deg.push_back(start.angle_sign * shot.commanded_deg);
  }

  AdjustmentResult result;
  std::vector<bool> slipped(shots.size(), false);
  std::vector<Fitted> points;
  std::vector<double> thresholds;
  if (options.rough_start) {
    thresholds.push_back(std::max(
        16.0, kFirstThresholdOfDiagonal * std::hypot(start.camera.width, start.camera.height)));
  }
  thresholds.insert(thresholds.end(), std::begin(kThresholdsPx), std::end(kThresholdsPx));
  for (const double threshold : thresholds) {
    const auto round_began = std::chrono::steady_clock::now();
    points.clear();
    for (size_t t = 0; t < tracks.size(); ++t) {
      if (auto fitted = fit_track(problem, s, t, threshold)) points.push_back(std::move(*fitted));
    }
    if (points.size() < kMinPoints) {
      throw std::runtime_error("the turntable adjustment fitted " + std::to_string(points.size()) +
                               " of " + std::to_string(tracks.size()) +
                               " tracks at the poses it started from (too few matches, or a "
                               "camera far from where the profile puts it)");
    }
    const int iterations = adjust(problem, s, points, slipped, threshold);
    const double focal_change = s.k.p[0] / start.camera.fx;
    if (!(focal_change < kMaxFocalChange && focal_change > 1 / kMaxFocalChange)) {
      throw std::runtime_error("the focal length ran from " + std::to_string(start.camera.fx) +
                               " to " + std::to_string(s.k.p[0]) +
                               " px: not a turntable seen this way round");
    }
    result.rounds.push_back(
        {threshold, points.size(), iterations,
         std::chrono::duration<double>(std::chrono::steady_clock::now() - round_began).count()});
    // After a rough start the first round's poses may still be far off: not judged.
    if (options.rough_start && result.rounds.size() == 1) continue;
    for (size_t i = 0; i < shots.size(); ++i) {
      const double expected = start.angle_sign * shots[i].commanded_deg;
      const double measured = measured_turn_deg(problem, s, i, points);
      const double offset = geometry::wrap_deg(measured - expected);
      if (!slipped[i] && std::abs(offset) > options.slip_deg) {
        slipped[i] = true;
        s.turn_deg[i] = measured;
        result.slipped.push_back({i, offset});
      }
    }
  }

  double squared = 0;
  for (const Fitted& point : points) {
    AdjustedPoint out{point.xyz, point.track, point.views, 0};
    for (size_t v : point.views) {
      const double e = problem.error_px(s, tracks[point.track][v], point.xyz);
      out.rms_error_px += e * e;
    }
    squared += out.rms_error_px;
    result.observations += point.views.size();
    out.rms_error_px = std::sqrt(out.rms_error_px / static_cast<double>(point.views.size()));
    result.points.push_back(std::move(out));
  }
  result.rms_error_px = std::sqrt(squared / static_cast<double>(result.observations));

  result.angle_sigma_deg = options.angle_sigma_deg;
  result.slip_deg = options.slip_deg;
  result.calibration = start;
  store(s.k, result.calibration.camera);
  result.calibration.rotation_at_zero = rotation_of(s.at_zero[0]);
  const bool any_upside_down = std::any_of(shots.begin(), shots.end(),
                                           [](const AdjustmentShot& a) { return a.upside_down; });
  if (any_upside_down) result.calibration.upside_down_at_zero = rotation_of(s.at_zero[1]);
  result.calibration.ring_rms_residual = 0;  // on the ring by construction
  double sum_sq = 0, largest = 0;
  for (size_t i = 0; i < shots.size(); ++i) {
    const double error =
        geometry::wrap_deg(s.turn_deg[i] - start.angle_sign * shots[i].commanded_deg);
    result.turn_deg.push_back(s.turn_deg[i]);
    result.angle_error_deg.push_back(error);
    for (AdjustmentResult::Slip& slip : result.slipped) {
      if (slip.shot == i) slip.offset_deg = error;
    }
    sum_sq += error * error;
    largest = std::max(largest, std::abs(error));
  }
  result.calibration.rms_angle_error_deg = std::sqrt(sum_sq / static_cast<double>(shots.size()));
  result.calibration.max_abs_angle_error_deg = largest;
  result.calibration.images = static_cast<int>(shots.size());
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  return result;
}

}  // namespace sfm
