// The turntable's platter in a fused cloud. Its top is textured and turns with the object, so the
// masks keep it and DBSCAN cannot drop it: the object stands on it, one cluster.
//
// With the turntable's geometry (remove_platter_at) the plane is where the machine puts it: across
// the ring's axis, the profile's camera height below the ring, refined to the densest plane
// within a few millimetres of there; everything on or below it, and everything beyond the
// platter's radius from the axis, is cut. Without it (remove_platter) the plane is guessed: the
// densest plane across the axis, wider than what stands on it.
#pragma once

#include <Eigen/Core>

#include "cloud/clean.h"
#include "cloud/point_cloud.h"

namespace cloud {

struct PlatterOptions {
  double bin_ratio = 0.005;  // histogram bin along the axis, of the cloud's height (2-98 %)
  double min_share = 0.05;   // the plane's bin must hold this share of the points
  double min_contrast = 5;   // and this many times the median occupied bin
  double margin_sigmas = 3;  // cut this many spreads of the plane's points above its centre
  // The platter reaches beyond the object standing on it; a plane no wider is the object's own.
  double min_width_ratio = 1.2;
};

// The cloud without the platter: the points below the plane's top (h = up · p below the cut).
// `up` points from the platter towards the cameras (need not be unit). When no bin qualifies as
// a plane, or the plane is no wider than what stands above it, the cloud comes back whole.
// `step` (may be null) gets "platter", the counts and the cut.
PointCloud remove_platter(const PointCloud& cloud, const Eigen::Vector3f& up,
                          const PlatterOptions& options, CleanStep* step);

// The platter as the turntable's geometry gives it, in the cloud's frame and units.
struct PlatterGeometry {
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();  // on the axis, at the expected platter top
  Eigen::Vector3f up = Eigen::Vector3f::UnitZ();     // the axis, towards the cameras
  float radius = 0;                                  // the platter's
  float unit_mm = 1;                                 // cloud units per millimetre
};

struct PlatterGeometryOptions {
  double search_mm = 15;     // the top may lie this far from the expected height
  double bin_mm = 0.5;       // height histogram bin
  double min_contrast = 4;   // the top's bin holds this many times the window's median bin
  double margin_sigmas = 3;  // the cut lies this many spreads of the top's points above it
  double min_margin_mm = 1;  // and at least this far above it
  double rim_margin_mm = 2;  // points this far beyond the platter's radius are cut
  double max_tilt_deg = 2;   // the top may lean this far off the axis (a warped or tilted disc)
};

// What remove_platter_at cut, for the log and metrics.json.
struct PlatterCut {
  Eigen::Vector3f normal = Eigen::Vector3f::UnitZ();  // of the top cut (the axis, or its own)
  double expected_height = 0;                         // along the axis, from the geometry
  double height = 0;                                  // the top found, on the axis
  bool refined = false;  // a plane stood out near the expected height (else nothing is cut)
  double cut = 0;        // on the axis: points up to this far above the top were removed
  size_t below = 0, outside = 0;
};

// The cloud without the platter of `geometry`; `cut` and `step` (may be null) say what went.
// When no plane stands out within search_mm of the expected top (a profile that is not this
// machine's), the cloud comes back whole with cut->refined false.
PointCloud remove_platter_at(const PointCloud& cloud, const PlatterGeometry& geometry,
                             const PlatterGeometryOptions& options, PlatterCut* cut,
                             CleanStep* step);

}  // namespace cloud
