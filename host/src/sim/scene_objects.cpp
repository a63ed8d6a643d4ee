#include "sim/scene_objects.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

#include "sim/scene_ply.h"
#include "sim/scene_texture.h"

namespace sim {
namespace {

constexpr float kPi = 3.14159265358979f;

float smoothstep(float e0, float e1, float x) {
  const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3 - 2 * t);
}

// A disc at height z facing `up` (+1) or down (-1), fanned from the centre in rings.
void add_disc(Mesh& mesh, float radius, float z, int segments) {
  const int rings = std::max(1, static_cast<int>(radius / 20));
  const int centre = static_cast<int>(mesh.positions.size());
  mesh.positions.emplace_back(0, 0, z);
  for (int r = 1; r <= rings; ++r) {
    for (int i = 0; i < segments; ++i) {
      const float a = 2 * kPi * i / segments, rr = radius * r / rings;
      mesh.positions.emplace_back(rr * std::cos(a), rr * std::sin(a), z);
    }
  }
  auto uv = [&](int v) { return Eigen::Vector2f(mesh.positions[v].head<2>() / kTexelMm); };
  auto ring_vertex = [&](int r, int i) { return centre + 1 + (r - 1) * segments + i % segments; };
  for (int i = 0; i < segments; ++i) {
    const int a = ring_vertex(1, i), b = ring_vertex(1, i + 1);
    mesh.add_triangle(centre, a, b, uv(centre), uv(a), uv(b));
  }
  for (int r = 2; r <= rings; ++r) {
    for (int i = 0; i < segments; ++i) {
      const int a = ring_vertex(r - 1, i), b = ring_vertex(r - 1, i + 1);
      const int c = ring_vertex(r, i), d = ring_vertex(r, i + 1);
      mesh.add_triangle(a, c, d, uv(a), uv(c), uv(d));
      mesh.add_triangle(a, d, b, uv(a), uv(d), uv(b));
    }
  }
}

}  // namespace

Mesh make_revolution(const std::vector<std::pair<float, float>>& profile, int segments,
                     bool close_ends) {
  Mesh mesh;
  float r_max = 0;
  for (const auto& p : profile) r_max = std::max(r_max, p.first);
  // The seam column is duplicated so that u runs on without wrapping inside a triangle.
  std::vector<float> arc(profile.size(), 0);
  for (size_t j = 1; j < profile.size(); ++j) {
    arc[j] = arc[j - 1] + std::hypot(profile[j].first - profile[j - 1].first,
                                     profile[j].second - profile[j - 1].second);
  }
  const int columns = segments + 1;
  for (const auto& [r, z] : profile) {
    for (int i = 0; i < columns; ++i) {
      const float a = 2 * kPi * i / segments;
      mesh.positions.emplace_back(r * std::cos(a), r * std::sin(a), z);
    }
  }
  auto uv = [&](size_t j, int i) {
    return Eigen::Vector2f(2 * kPi * r_max * i / segments / kTexelMm, arc[j] / kTexelMm);
  };
  for (size_t j = 1; j < profile.size(); ++j) {
    for (int i = 0; i < segments; ++i) {
      const int a = static_cast<int>((j - 1) * columns + i), b = a + 1;
      const int c = static_cast<int>(j * columns + i), d = c + 1;
      mesh.add_triangle(a, b, d, uv(j - 1, i), uv(j - 1, i + 1), uv(j, i + 1));
      mesh.add_triangle(a, d, c, uv(j - 1, i), uv(j, i + 1), uv(j, i));
    }
  }
  mesh.compute_normals();
  if (!close_ends) return mesh;
  // End discs get their own vertices: a sharp edge, flat normals.
  Mesh caps;
  if (profile.front().first > 0)
    add_disc(caps, profile.front().first, profile.front().second, segments);
  if (profile.back().first > 0)
    add_disc(caps, profile.back().first, profile.back().second, segments);
  caps.compute_normals();
  mesh.append(caps);
  return mesh;
}

Mesh make_bunny(const std::filesystem::path& ply, float height_mm) {
  Mesh mesh = read_ply_mesh(ply);
  Eigen::AlignedBox3f box;
  for (auto& p : mesh.positions) {
    p = Eigen::Vector3f(p.x(), -p.z(), p.y());  // Y up to Z up, a proper rotation about X
    box.extend(p);
  }
  const float scale = height_mm / box.sizes().z();
  const Eigen::Vector3f shift(-box.center().x(), -box.center().y(), -box.min().z());
  for (auto& p : mesh.positions) p = (p + shift) * scale;
  mesh.compute_normals();
  box_map(mesh);
  return mesh;
}

Mesh make_vase() {
  std::vector<std::pair<float, float>> profile;
  for (int k = 0; k <= 60; ++k) {
    const float z = 150.0f * k / 60;
    const float belly = 16 * std::sin(kPi * std::min(z, 115.0f) / 115.0f);
    const float r = 30 + belly - 12 * smoothstep(95, 130, z) + 7 * smoothstep(135, 150, z);
    profile.emplace_back(r, z);
  }
  return make_revolution(profile, 96, true);
}

Mesh make_ball(float radius_mm, float cut_mm) {
  // From the cut (z = 0) over the ball to its top pole: the centre is radius - cut above the cut.
  const float centre = radius_mm - cut_mm;
  const float start = std::acos(-centre / radius_mm);
  std::vector<std::pair<float, float>> profile;
  for (int k = 0; k <= 64; ++k) {
    const float polar = start * (1 - float(k) / 64);
    profile.emplace_back(radius_mm * std::sin(polar), centre + radius_mm * std::cos(polar));
  }
  profile.front().second = 0;
  profile.back().first = 0;
  return make_revolution(profile, 96, true);
}

Mesh make_egg() {
  std::vector<std::pair<float, float>> profile;
  for (int k = 0; k <= 48; ++k) {
    const float t = 0.05f + 0.95f * k / 48;
    profile.emplace_back(44 * std::pow(std::sin(kPi * t), 0.6f) * (1 - 0.12f * t), 100 * t - 5);
  }
  profile.back().first = 0;
  for (auto& p : profile) p.second -= profile.front().second;
  return make_revolution(profile, 96, true);
}

Mesh make_box(const Eigen::Vector3f& size) {
  Mesh mesh;
  const Eigen::Vector3f h(size.x() / 2, size.y() / 2, 0);
  const Eigen::Vector3f o(-h.x(), -h.y(), 0);
  const Eigen::Vector3f ex(size.x(), 0, 0), ey(0, size.y(), 0), ez(0, 0, size.z());
  const Eigen::Vector3f faces[6][3] = {{o, ex, ey},      {o + ez, ex, ey}, {o, ex, ez},
                                       {o + ey, ex, ez}, {o, ey, ez},      {o + ex, ey, ez}};
  for (const auto& f : faces) mesh.append(make_rectangle(f[0], f[1], f[2], 1, 1.0f));
  return mesh;
}

Mesh make_platter(float radius_mm, float thickness_mm) {
  Mesh mesh;
  add_disc(mesh, radius_mm, 0, 128);
  mesh.compute_normals();
  // The underside is never seen: the rim stays open below.
  mesh.append(make_revolution({{radius_mm, -thickness_mm}, {radius_mm, 0}}, 128, false));
  return mesh;
}

Mesh make_cylinder(float radius_mm, float z0, float z1) {
  return make_revolution({{radius_mm, z0}, {radius_mm, z1}}, 96, false);
}

Mesh make_rectangle(const Eigen::Vector3f& origin, const Eigen::Vector3f& edge_u,
                    const Eigen::Vector3f& edge_v, int n, float uv_scale) {
  Mesh mesh;
  const float lu = edge_u.norm() / kTexelMm * uv_scale, lv = edge_v.norm() / kTexelMm * uv_scale;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      mesh.positions.push_back(origin + edge_u * (float(i) / n) + edge_v * (float(j) / n));
    }
  }
  auto uv = [&](int i, int j) { return Eigen::Vector2f(lu * i / n, lv * j / n); };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      mesh.add_triangle(a, b, d, uv(i, j), uv(i + 1, j), uv(i + 1, j + 1));
      mesh.add_triangle(a, d, c, uv(i, j), uv(i + 1, j + 1), uv(i, j + 1));
    }
  }
  mesh.compute_normals();
  return mesh;
}

void box_map(Mesh& mesh) {
  mesh.corner_uv.clear();
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3f& a = mesh.positions[t.x()];
    const Eigen::Vector3f n =
        (mesh.positions[t.y()] - a).cross(mesh.positions[t.z()] - a).cwiseAbs();
    int axis = 0;
    n.maxCoeff(&axis);
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    // Each projection starts elsewhere in the texture, so the three do not repeat each other.
    const Eigen::Vector2f offset(331.0f * axis, 587.0f * axis);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3f& p = mesh.positions[t[k]];
      mesh.corner_uv.push_back(Eigen::Vector2f(p[u], p[v]) / kTexelMm + offset);
    }
  }
}

}  // namespace sim
