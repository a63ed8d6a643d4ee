// PLY input and output of scene meshes, through PCL's PLY reader and writer (ASCII and binary
// PLY, any vertex properties; only x, y, z and the faces are used).
#pragma once

#include <filesystem>

#include "sim/scene.h"

namespace sim {

// Positions and triangles of a PLY file (polygons are fanned into triangles); no normals or
// texture coordinates. Throws std::runtime_error naming the file when it cannot be read or
// holds no triangles.
Mesh read_ply_mesh(const std::filesystem::path& path);

// Writes positions and triangles as a binary little-endian PLY. Throws std::runtime_error on
// failure.
void write_ply_mesh(const Mesh& mesh, const std::filesystem::path& path);

}  // namespace sim
