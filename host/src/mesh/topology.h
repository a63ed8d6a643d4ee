// What a printer or a slicer asks of a mesh: closed (every edge shared by exactly two triangles),
// one part, and its volume. Written here because the checks are a few lines over an edge map;
// admesh, which the tests use as the outside judge, is a program, not a library.
#pragma once

#include <cstddef>

#include "cloud/point_cloud.h"

namespace mesh {

struct Topology {
  size_t vertices = 0, triangles = 0;
  size_t open_edges = 0;          // used by one triangle: a hole's rim
  size_t non_manifold_edges = 0;  // used by three or more
  size_t components = 0;          // parts joined by shared edges
  double volume = 0;              // signed (positive when the triangles face outwards)
  double area = 0;
  bool watertight() const { return open_edges == 0 && non_manifold_edges == 0 && triangles > 0; }
};

Topology topology(const cloud::TriangleMesh& mesh);

// The mesh with vertices at the same position merged (the first one's colour kept), and the
// triangles that then repeat a vertex dropped.
cloud::TriangleMesh welded(const cloud::TriangleMesh& mesh);

// The mesh with every hole (a loop of open edges) closed by a fan from the loop's centroid, a
// vertex added there: PCL's Poisson leaves thin cracks where its octree changes depth, and a
// printer needs none. Returns how many holes were closed in *holes (may be null).
cloud::TriangleMesh with_holes_closed(const cloud::TriangleMesh& mesh, size_t* holes);

// The part with the most triangles, its vertices renumbered (colours kept).
cloud::TriangleMesh largest_component(const cloud::TriangleMesh& mesh);

}  // namespace mesh
