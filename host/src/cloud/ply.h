// PLY files: the dense cloud COLMAP's stereo_fusion writes, the cleaned cloud.ply the scanner
// delivers, and reference meshes. Written by hand because PCL's PLY writer names normals
// normal_x.. (MeshLab and Open3D read nx..) and appends a camera element, and its mesh reader needs
// VTK; the format is small and documented (paulbourke.net/dataformats/ply).
#pragma once

#include <filesystem>

#include "cloud/point_cloud.h"

namespace cloud {

// Reads the vertex element: x, y, z, and nx, ny, nz and red, green, blue when present. ASCII,
// binary little- and big-endian. Throws std::runtime_error naming the file and the problem.
PointCloud read_ply_cloud(const std::filesystem::path& path);

// Reads vertices and faces (polygons split into triangle fans). Throws like read_ply_cloud.
TriangleMesh read_ply_mesh(const std::filesystem::path& path);

// Writes binary little-endian PLY: float x y z, float nx ny nz and uchar red green blue when the
// cloud has them. Throws std::runtime_error when the file cannot be written.
void write_ply(const PointCloud& cloud, const std::filesystem::path& path);

}  // namespace cloud
