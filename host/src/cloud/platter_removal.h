// The turntable's platter in a fused cloud. Its top is textured and turns with the object, so the
// masks keep it and DBSCAN cannot drop it: the object stands on it, one cluster. It is the densest
// plane across the turntable axis, at the object's foot, wider than the object, seen only from the
// cameras' side; the platter step cuts that plane and everything below it.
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

}  // namespace cloud
