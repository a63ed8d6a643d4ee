// The project's point cloud and triangle mesh: plain arrays of Eigen vectors, single precision
// (COLMAP's fused.ply is float too). Normals and colours are either empty or one per point.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace cloud {

using Color = std::array<uint8_t, 3>;  // red, green, blue

struct PointCloud {
  std::vector<Eigen::Vector3f> points;
  std::vector<Eigen::Vector3f> normals;
  std::vector<Color> colors;

  size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }
  bool has_normals() const { return !normals.empty(); }
  bool has_colors() const { return !colors.empty(); }

  // The points whose flag is set, with their normals and colours, in order.
  PointCloud select(const std::vector<uint8_t>& keep) const;
};

struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Color> colors;               // empty or one per vertex
  std::vector<Eigen::Vector3i> triangles;  // indices into vertices, counter-clockwise outside
};

}  // namespace cloud
