// Trimming a closed surface where nothing holds it: the faces far from every point of the cloud
// it was made from (Poisson's guess over what no camera saw), or flagged by another test (the
// visual hull). What is left is closed again by topology.h's with_holes_closed.
#pragma once

#include <vector>

#include "cloud/point_cloud.h"

namespace mesh {

// For each vertex of `mesh`, whether no point of `points` lies within `distance` of it.
std::vector<bool> unsupported_vertices(const cloud::TriangleMesh& mesh,
                                       const std::vector<Eigen::Vector3f>& points, double distance);

// The mesh without the triangles that use a flagged vertex, and without the vertices no
// triangle uses any more (colours kept); then without the vertices where two holes would meet
// (a bow-tie), so that every hole left is one loop that with_holes_closed closes.
cloud::TriangleMesh without_vertices(const cloud::TriangleMesh& mesh,
                                     const std::vector<bool>& removed);

}  // namespace mesh
