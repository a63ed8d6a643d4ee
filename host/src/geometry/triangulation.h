// A 3-D point from its rays in two or more posed cameras: the linear (DLT) solution, which the
// turntable adjustment then refines with the poses. Written here because COLMAP ships no library
// in Debian and OpenCV's triangulatePoints takes two views only.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "geometry/pose.h"

namespace geometry {

// The point whose projections best fit `rays` (each a normalised image point x/z, y/z in the
// camera of the same index in `poses`), in the least-squares sense of the DLT. nullopt for fewer
// than two views or a degenerate system.
std::optional<Eigen::Vector3d> triangulate(const std::vector<Pose>& poses,
                                           const std::vector<Eigen::Vector2d>& rays);

// Largest angle, in degrees, between the rays from two of `centers` to `point`: how much depth
// the views give it (COLMAP keeps points seen at 1.5° or more).
double largest_ray_angle_deg(const Eigen::Vector3d& point,
                             const std::vector<Eigen::Vector3d>& centers);

}  // namespace geometry
