#include "cloud/voxel.h"

#include <tbb/parallel_sort.h>

#include <cmath>
#include <numeric>
#include <stdexcept>

namespace cloud {

VoxelGrid voxelize(const std::vector<Eigen::Vector3f>& points, float size) {
  if (!(size > 0) || !std::isfinite(size)) {
    throw std::invalid_argument("voxelize: the voxel size must be positive");
  }
  // 21 bits per axis: room for 2 million voxels along each side of the cloud's box.
  Eigen::Vector3f low = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  for (const Eigen::Vector3f& p : points) low = low.cwiseMin(p);
  std::vector<uint64_t> keys(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3f cell = ((points[i] - low) / size).array().floor();
    if ((cell.array() >= float(1 << 21)).any()) {
      throw std::invalid_argument("voxelize: the cloud spans more than 2^21 voxels on an axis");
    }
    keys[i] = (uint64_t(cell.x()) << 42) | (uint64_t(cell.y()) << 21) | uint64_t(cell.z());
  }
  std::vector<uint32_t> order(points.size());
  std::iota(order.begin(), order.end(), 0u);
  tbb::parallel_sort(order.begin(), order.end(),
                     [&keys](uint32_t a, uint32_t b) { return keys[a] < keys[b]; });
  VoxelGrid grid;
  grid.voxel_of.resize(points.size());
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < order.size(); ++i) {
    if (i == 0 || keys[order[i]] != keys[order[i - 1]]) {
      if (i > 0) grid.centroids.push_back((sum / grid.counts.back()).cast<float>());
      grid.counts.push_back(0);
      sum.setZero();
    }
    sum += points[order[i]].cast<double>();
    ++grid.counts.back();
    grid.voxel_of[order[i]] = static_cast<uint32_t>(grid.counts.size() - 1);
  }
  if (!order.empty()) grid.centroids.push_back((sum / grid.counts.back()).cast<float>());
  return grid;
}

}  // namespace cloud
