#include "stl_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace mechanics {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& why) {
  throw std::runtime_error(path.string() + ": " + why);
}

size_t vertex_index(Mesh* mesh, std::map<Vec3, size_t>* index, const Vec3& v) {
  const auto [it, added] = index->emplace(v, mesh->vertices.size());
  if (added) mesh->vertices.push_back(v);
  return it->second;
}

// Builds a mesh from unwelded triangle corners.
Mesh weld(const std::vector<Vec3>& corners) {
  Mesh mesh;
  std::map<Vec3, size_t> index;
  for (size_t i = 0; i + 2 < corners.size(); i += 3) {
    mesh.triangles.push_back({vertex_index(&mesh, &index, corners[i]),
                              vertex_index(&mesh, &index, corners[i + 1]),
                              vertex_index(&mesh, &index, corners[i + 2])});
  }
  return mesh;
}

std::vector<Vec3> read_ascii(const std::filesystem::path& path, std::istream& in) {
  std::vector<Vec3> corners;
  std::string word;
  size_t in_facet = 0;
  while (in >> word) {
    if (word == "vertex") {
      Vec3 v;
      if (!(in >> v[0] >> v[1] >> v[2])) fail(path, "bad vertex line");
      corners.push_back(v);
      ++in_facet;
    } else if (word == "endfacet") {
      if (in_facet != 3) fail(path, "a facet without three vertices");
      in_facet = 0;
    }
  }
  return corners;
}

std::vector<Vec3> read_binary(const std::filesystem::path& path, const std::string& data) {
  if (data.size() < 84) fail(path, "too short for a binary STL");
  uint32_t count;
  std::memcpy(&count, data.data() + 80, 4);
  if (data.size() != 84 + uint64_t{count} * 50)
    fail(path, "binary STL size does not match its facet count");
  std::vector<Vec3> corners;
  for (uint32_t f = 0; f < count; ++f) {
    for (int c = 0; c < 3; ++c) {
      float xyz[3];
      std::memcpy(xyz, data.data() + 84 + f * 50 + 12 + c * 12, 12);
      corners.push_back({xyz[0], xyz[1], xyz[2]});
    }
  }
  return corners;
}

}  // namespace

Mesh read_stl(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) fail(path, "cannot open");
  std::stringstream buffer;
  buffer << file.rdbuf();
  const std::string data = buffer.str();
  // "solid" also starts some binary headers: ASCII only when a facet keyword follows.
  const bool ascii = data.rfind("solid", 0) == 0 && data.find("facet", 0) != std::string::npos;
  std::vector<Vec3> corners;
  if (ascii) {
    std::istringstream in(data);
    corners = read_ascii(path, in);
  } else {
    corners = read_binary(path, data);
  }
  if (corners.empty()) fail(path, "no facets");
  return weld(corners);
}

void add_triangle(Mesh* mesh, const Vec3& a, const Vec3& b, const Vec3& c) {
  std::map<Vec3, size_t> index;
  for (size_t i = 0; i < mesh->vertices.size(); ++i) index.emplace(mesh->vertices[i], i);
  mesh->triangles.push_back({vertex_index(mesh, &index, a), vertex_index(mesh, &index, b),
                             vertex_index(mesh, &index, c)});
}

std::string ManifoldReport::summary() const {
  std::ostringstream s;
  s << "open_edges=" << open_edges << " overused_edges=" << overused_edges
    << " degenerate_triangles=" << degenerate_triangles << " volume=" << volume;
  return s.str();
}

ManifoldReport check_manifold(const Mesh& mesh) {
  ManifoldReport report;
  std::map<std::pair<size_t, size_t>, int> half_edges;
  for (const auto& t : mesh.triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) {
      ++report.degenerate_triangles;
      continue;
    }
    for (int i = 0; i < 3; ++i) ++half_edges[{t[i], t[(i + 1) % 3]}];
    // Divergence theorem: the signed volume of the tetrahedra from the origin.
    const Vec3& a = mesh.vertices[t[0]];
    const Vec3& b = mesh.vertices[t[1]];
    const Vec3& c = mesh.vertices[t[2]];
    report.volume += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                      a[2] * (b[0] * c[1] - b[1] * c[0])) /
                     6.0;
  }
  for (const auto& [edge, uses] : half_edges) {
    if (uses > 1) ++report.overused_edges;
    if (half_edges.find({edge.second, edge.first}) == half_edges.end()) ++report.open_edges;
  }
  return report;
}

Box bounding_box(const Mesh& mesh) {
  Box box{{INFINITY, INFINITY, INFINITY}, {-INFINITY, -INFINITY, -INFINITY}};
  for (const Vec3& v : mesh.vertices) {
    for (int i = 0; i < 3; ++i) {
      box.min[i] = std::min(box.min[i], v[i]);
      box.max[i] = std::max(box.max[i], v[i]);
    }
  }
  return box;
}

double max_radius(const Mesh& mesh) {
  double r_max = 0;
  for (const Vec3& v : mesh.vertices) r_max = std::max(r_max, std::hypot(v[0], v[1]));
  return r_max;
}

int count_teeth(const Mesh& mesh, double tip_band) {
  const double r_max = max_radius(mesh);
  std::vector<double> angles;
  for (const Vec3& v : mesh.vertices) {
    if (std::hypot(v[0], v[1]) >= r_max - tip_band) angles.push_back(std::atan2(v[1], v[0]));
  }
  if (angles.size() < 2) return static_cast<int>(angles.size());
  std::sort(angles.begin(), angles.end());
  std::vector<double> gaps;
  for (size_t i = 0; i < angles.size(); ++i) {
    const double next = i + 1 < angles.size() ? angles[i + 1] : angles[0] + 2 * M_PI;
    gaps.push_back(next - angles[i]);
  }
  // The gaps between teeth are the widest; those across one tooth's tip are much narrower.
  const double threshold = 0.5 * *std::max_element(gaps.begin(), gaps.end());
  return static_cast<int>(
      std::count_if(gaps.begin(), gaps.end(), [&](double g) { return g > threshold; }));
}

}  // namespace mechanics
