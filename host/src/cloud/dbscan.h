// DBSCAN (Ester et al. 1996) over a cloud's points, to keep the scanned object and drop the
// background and floating specks. Exact for clouds up to `max_points`; larger clouds are clustered
// on a voxel grid (each voxel weighted by its points) and the labels carried back to every point,
// so memory stays bounded. Multi-threaded with TBB; radius queries on a uniform grid of cell eps
// (cloud/grid.h).
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace cloud {

struct DbscanOptions {
  float eps = 0;                  // neighbourhood radius; 0: automatic, from the k-distance curve
  size_t min_points = 10;         // a core point has this many points within eps, itself included
  size_t max_points = 2'000'000;  // above this, cluster voxel centroids of side eps / 2
};

struct DbscanResult {
  // One per point: -1 noise, else the cluster, 0 being the largest (ties: lowest point index).
  std::vector<int32_t> labels;
  size_t clusters = 0;
  float eps = 0;                // the radius used
  bool downsampled = false;     // clustered on voxels
  size_t clustered_points = 0;  // points (or voxels) the clustering itself saw
};

// Clusters `points`. Border points join the cluster of their nearest core point. Throws
// std::invalid_argument for min_points 0, or when eps must be chosen and cannot be (all points
// coincide, or fewer than min_points + 1 points).
DbscanResult dbscan(const std::vector<Eigen::Vector3f>& points, const DbscanOptions& options);

// The same clustering with a weight per point (a voxel's point count): a point is core when the
// weights within eps sum to min_points.
DbscanResult dbscan_weighted(const std::vector<Eigen::Vector3f>& points,
                             const std::vector<uint32_t>& weights, float eps, size_t min_points);

// eps from the knee of the sorted distances to each point's min_points-th neighbour (itself not
// counted), over at most `sample` evenly spread points: the distance where dense points end and
// scattered ones begin. Throws like dbscan.
float auto_eps(const std::vector<Eigen::Vector3f>& points, size_t min_points,
               size_t sample = 20000);

// 1 for the points of cluster 0, the largest.
std::vector<uint8_t> largest_cluster(const DbscanResult& result);

}  // namespace cloud
