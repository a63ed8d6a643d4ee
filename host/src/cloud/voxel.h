// Voxel grids: the down-sampled cloud DBSCAN clusters when a cloud is large, and the map from
// each point to its voxel that carries the labels back.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace cloud {

struct VoxelGrid {
  std::vector<Eigen::Vector3f> centroids;  // one per occupied voxel
  std::vector<uint32_t> counts;            // points in each voxel
  std::vector<uint32_t> voxel_of;          // one per input point: its voxel
};

// Groups `points` into cubes of side `size` (> 0). Throws std::invalid_argument otherwise.
VoxelGrid voxelize(const std::vector<Eigen::Vector3f>& points, float size);

}  // namespace cloud
