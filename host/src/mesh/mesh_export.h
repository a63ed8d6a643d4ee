// The mesh files a user takes elsewhere, written by assimp: STL (binary, for slicers), GLB
// (binary glTF 2 with vertex colours, for the web, Blender and AR), OBJ with its MTL, PLY
// (ASCII, with colours); a GLB with a texture atlas instead of colours. Read back by assimp as well
// (`scanhost export`, the tests).
#pragma once

#include <filesystem>

#include "cloud/point_cloud.h"
#include "mesh/texture_atlas.h"

namespace mesh {

enum class MeshFormat { kStl, kGlb, kObj, kPly };

// Writes `mesh` (millimetres, or model units) to `path`. glTF counts in metres, so a GLB is
// written at `metres_per_unit` (0.001 for millimetres); and its up is +y, so a GLB's root node
// turns the mesh's +z (the platter's axis) to +y, its vertices as they are. OBJ also writes the MTL
// beside it. Throws std::runtime_error with assimp's reason when the file cannot be written.
void write_mesh(const cloud::TriangleMesh& mesh, MeshFormat format,
                const std::filesystem::path& path, double metres_per_unit = 0.001);

// Writes `textured` as a GLB: one vertex per face corner (each has its own place in the atlas),
// the atlas embedded as a JPEG and the material's base colour texture, no vertex colours. In
// `metres_per_unit` as write_mesh. Throws std::runtime_error as write_mesh.
void write_textured_glb(const TexturedMesh& textured, const std::filesystem::path& path,
                        double metres_per_unit = 0.001);

// Reads a mesh file assimp knows, triangulated, vertices at one position joined, colours kept. A
// GLB comes back in millimetres when written by write_mesh at 0.001. Throws std::runtime_error.
cloud::TriangleMesh read_mesh(const std::filesystem::path& path, double metres_per_unit = 0.001);

}  // namespace mesh
