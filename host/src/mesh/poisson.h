// Screened Poisson surface reconstruction (Kazhdan and Hoppe 2013) of an oriented cloud, by PCL's
// pcl::Poisson, which is Kazhdan's own code. The surface is an iso-surface of an indicator
// function, so it comes out closed; its octree depth is chosen from the cloud's density, so a
// small cloud is not asked for more detail than it holds.
#pragma once

#include "cloud/point_cloud.h"

namespace mesh {

struct PoissonOptions {
  int depth = 0;  // octree depth; 0: from the point spacing
  int min_depth = 5, max_depth = 10;
  double cell_per_spacing = 2;    // the automatic depth's finest cell, in point spacings
  double point_weight = 4;        // the screening: how closely the surface follows the points
  double samples_per_node = 1.5;  // points per octree leaf at least (noise)
  double scale = 2;               // the octree's cube, of the cloud's bounding cube
  int threads = 2;
};

struct PoissonResult {
  cloud::TriangleMesh mesh;
  int depth = 0;
  double spacing = 0;  // the cloud's median distance to the nearest point
};

// The median distance from a point to its nearest other point, over at most `sample` evenly
// spread points. Throws std::invalid_argument for fewer than 2 points.
double point_spacing(const cloud::PointCloud& cloud, size_t sample = 20000);

// Throws std::invalid_argument for a cloud without normals, with fewer than 100 points, or whose
// points all coincide; std::runtime_error when PCL returns no surface.
PoissonResult poisson_surface(const cloud::PointCloud& cloud, const PoissonOptions& options);

}  // namespace mesh
