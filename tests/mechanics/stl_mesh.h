// Triangle meshes read from STL files and the checks a printable part must pass: a closed,
// consistently oriented 2-manifold of positive volume, and (for gears) its number of teeth.
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace mechanics {

using Vec3 = std::array<double, 3>;

struct Mesh {
  std::vector<Vec3> vertices;                    // welded: exactly equal coordinates are one vertex
  std::vector<std::array<size_t, 3>> triangles;  // counter-clockwise seen from outside
};

// Reads an ASCII or binary STL; throws std::runtime_error naming the file and the problem.
Mesh read_stl(const std::filesystem::path& path);

// Adds a triangle by its corners, welding them with the vertices already there.
void add_triangle(Mesh* mesh, const Vec3& a, const Vec3& b, const Vec3& c);

struct ManifoldReport {
  size_t open_edges = 0;      // edges with no opposite half-edge (holes)
  size_t overused_edges = 0;  // half-edges used more than once (non-manifold or flipped facets)
  size_t degenerate_triangles = 0;  // two equal corners
  double volume = 0;                // signed; positive when the facets face outwards

  bool closed_manifold() const {
    return open_edges == 0 && overused_edges == 0 && degenerate_triangles == 0 && volume > 0;
  }
  std::string summary() const;
};

// Edge-manifold check: every edge is shared by exactly two triangles that traverse it in
// opposite directions.
ManifoldReport check_manifold(const Mesh& mesh);

struct Box {
  Vec3 min, max;
};
Box bounding_box(const Mesh& mesh);

// The largest distance of a vertex from the z axis.
double max_radius(const Mesh& mesh);

// Teeth of a spur gear whose axis is z through the origin: the clusters of vertices, by angle,
// within `tip_band` mm of the largest radius.
int count_teeth(const Mesh& mesh, double tip_band);

}  // namespace mechanics
