// The mesh stage of a reconstruction: from the cleaned cloud to the files a user prints or
// shares. In the platter's frame, in millimetres, when the dense stage found the platter (else in
// the model's units, said as such): screened Poisson (mesh/poisson.h), trimmed where no point
// holds it and outside the visual hull of the dense masks (mesh/trim.h, mesh/visual_hull.h), the
// underside closed flat at the platter's top (mesh/flat_bottom.h), the largest part kept and its
// holes closed, colours from the best views (mesh/view_colors.h; the cloud's where none sees
// it); then mesh.stl, mesh.obj (+ .mtl) and mesh.ply at full detail and mesh.glb simplified for
// the web (with a texture atlas instead of colours when asked).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>

#include "mesh/poisson.h"
#include "mesh/topology.h"
#include "mesh/visual_hull.h"
#include "pipeline/dense_stage.h"

namespace pipeline {

struct MeshOptions {
  bool open_bottom = false;       // no flat underside: the Poisson surface as it closes itself
  size_t web_triangles = 200000;  // mesh.glb's at most
  mesh::PoissonOptions poisson;
  // Poisson's surface is cut where no point of the cloud lies within this many point spacings,
  // and where the views see it outside their masks; the cut is closed again (or undone when it
  // cannot be).
  bool trim = true;
  double unsupported_spacings = 8;
  mesh::HullOptions hull;
  bool colors_from_views = true;  // else the cloud's colours alone
  // mesh.glb with a texture atlas from the photographs (mesh/texture_atlas.h) instead of vertex
  // colours; the other files keep their vertex colours.
  bool texture = false;
};

struct MeshResult {
  std::string units;        // "mm" (the platter's frame) or "model units"
  int depth = 0;            // the Poisson octree's
  double spacing = 0;       // the cloud's point spacing, in `units`
  mesh::Topology topology;  // of the print mesh (mesh.stl)
  size_t web_triangles = 0;
  size_t bottom_points = 0;              // laid under the foot
  size_t unsupported_vertices = 0;       // trimmed: no point near
  size_t hull_views = 0;                 // views with a mask that judged the visual hull
  size_t outside_hull_vertices = 0;      // trimmed: outside it
  bool trim_undone = false;              // the trim left the surface open: the untrimmed one kept
  size_t colored_from_views = 0;         // vertices whose colour came from the photographs
  size_t holes_closed = 0;               // cracks in Poisson's surface and the trims, closed
  size_t textured_faces = 0;             // with a texture: faces whose picture came from a view
  std::pair<int, int> atlas_size{0, 0};  // with a texture: the atlas's width and height
  std::filesystem::path stl, glb, obj, ply;
  double seconds = 0;
};

// The views come from <workspace>/dense: its undistorted sparse model and images/ (colours), and
// masks/ (the visual hull; without them the mesh is trimmed by the cloud alone). Without images
// the colours are the cloud's. Throws
// std::invalid_argument (a cloud too small or without normals to mesh) or std::runtime_error with a
// message for the user.
MeshResult run_mesh_stage(const DenseResult& dense, const std::filesystem::path& workspace,
                          const MeshOptions& options);

}  // namespace pipeline
