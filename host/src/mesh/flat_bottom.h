// The underside a turntable's cameras never see, closed flat at the platter's top. The cloud is
// in the platter frame (z up, the top at z = 0): points are laid on the top under the object's
// foot, facing down, so that the Poisson surface closes there along the top instead of bulging
// into the platter; what still dips below it is moved up onto it afterwards.
#pragma once

#include "cloud/point_cloud.h"

namespace mesh {

struct FlatBottomOptions {
  double band_spacings = 6;   // the foot: the cloud's points this many spacings above its lowest
  double close_spacings = 4;  // gaps in the foot's outline up to this wide are bridged
};

// Points and normals (no colours) at z = 0, `spacing` apart, under the foot: the foot's points
// projected on the top on a grid of `spacing`, closed and filled (OpenCV), one point per cell.
// Empty for an empty cloud.
cloud::PointCloud bottom_support(const cloud::PointCloud& cloud, double spacing,
                                 const FlatBottomOptions& options);

// Moves every vertex below z = 0 onto it.
void flatten_below_top(cloud::TriangleMesh& mesh);

}  // namespace mesh
