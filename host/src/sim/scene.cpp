#include "sim/scene.h"

#include <Eigen/Geometry>

#include <cmath>
#include <stdexcept>

#include "sim/scene_objects.h"
#include "sim/scene_texture.h"

namespace sim {

void Mesh::add_triangle(int a, int b, int c, const Eigen::Vector2f& ua, const Eigen::Vector2f& ub,
                        const Eigen::Vector2f& uc) {
  triangles.emplace_back(a, b, c);
  corner_uv.push_back(ua);
  corner_uv.push_back(ub);
  corner_uv.push_back(uc);
}

void Mesh::append(const Mesh& other) {
  const int base = static_cast<int>(positions.size());
  positions.insert(positions.end(), other.positions.begin(), other.positions.end());
  normals.insert(normals.end(), other.normals.begin(), other.normals.end());
  for (const auto& t : other.triangles) triangles.push_back(t + Eigen::Vector3i::Constant(base));
  corner_uv.insert(corner_uv.end(), other.corner_uv.begin(), other.corner_uv.end());
}

void Mesh::compute_normals() {
  normals.assign(positions.size(), Eigen::Vector3f::Zero());
  for (const auto& t : triangles) {
    const Eigen::Vector3f n = (positions[t.y()] - positions[t.x()])
                                  .cross(positions[t.z()] - positions[t.x()]);  // length: 2·area
    for (int k = 0; k < 3; ++k) normals[t[k]] += n;
  }
  for (auto& n : normals) {
    const float len = n.norm();
    n = len > 0 ? Eigen::Vector3f(n / len) : Eigen::Vector3f::UnitZ();
  }
}

Eigen::AlignedBox3f Mesh::bounds() const {
  Eigen::AlignedBox3f box;
  for (const auto& p : positions) box.extend(p);
  return box;
}

Mesh Scene::object_mesh() const {
  Mesh all;
  for (const auto& m : turning) {
    if (m.part == Part::kObject) all.append(m);
  }
  return all;
}

ObjectKind parse_object_kind(const std::string& name) {
  if (name == "bunny") return ObjectKind::kBunny;
  if (name == "vase") return ObjectKind::kVase;
  if (name == "box") return ObjectKind::kBox;
  if (name == "ball") return ObjectKind::kBall;
  if (name == "plain") return ObjectKind::kPlain;
  throw std::invalid_argument("unknown object '" + name + "' (bunny, vase, box, ball or plain)");
}

namespace {

Mesh placed(Mesh mesh, const PlacedObject& where) {
  const Eigen::Matrix3f r =
      Eigen::AngleAxisf(where.yaw_deg * 3.14159265f / 180, Eigen::Vector3f::UnitZ()).matrix();
  const Eigen::Vector3f t(where.offset_mm.x(), where.offset_mm.y(), 0);
  for (auto& p : mesh.positions) p = r * (where.scale * p) + t;
  for (auto& n : mesh.normals) n = r * n;
  return mesh;
}

void tilt(Mesh& mesh, float deg) {
  const Eigen::Matrix3f r =
      Eigen::AngleAxisf(deg * 3.14159265f / 180, Eigen::Vector3f::UnitX()).matrix();
  for (auto& p : mesh.positions) p = r * p;
  for (auto& n : mesh.normals) n = r * n;
}

}  // namespace

Scene build_scene(const SceneOptions& o) {
  Scene scene;
  enum : int { kPlatterTex, kWallTex, kTableTex, kBaseTex, kMatteTex };
  scene.textures = {
      make_texture(o.printed_platter ? TextureStyle::kFeatureMat : TextureStyle::kRubberMat,
                   o.texture_seed + (o.printed_platter ? 13 : 0)),
      make_texture(TextureStyle::kPosters, o.texture_seed),
      make_texture(TextureStyle::kWood, o.texture_seed),
      make_texture(TextureStyle::kRubberMat, o.texture_seed + 7),
      make_texture(TextureStyle::kMatte, o.texture_seed)};

  const float radius = o.platter_diameter_mm / 2;
  Mesh platter = make_platter(radius, o.platter_thickness_mm);
  platter.part = Part::kPlatter;
  platter.texture = kPlatterTex;
  scene.turning.push_back(std::move(platter));

  for (size_t i = 0; i < o.objects.size(); ++i) {
    const PlacedObject& obj = o.objects[i];
    Mesh mesh;
    switch (obj.kind) {
      case ObjectKind::kBunny:
        mesh = make_bunny(o.bunny_ply, o.bunny_height_mm);
        break;
      case ObjectKind::kVase:
        mesh = make_vase();
        break;
      case ObjectKind::kBox:
        mesh = make_box(Eigen::Vector3f(80, 60, 70));
        break;
      case ObjectKind::kBall:
        mesh = make_ball(40, 8);
        break;
      case ObjectKind::kPlain:
        mesh = make_egg();
        break;
    }
    mesh = placed(std::move(mesh), obj);
    mesh.part = Part::kObject;
    if (obj.kind == ObjectKind::kPlain) {
      mesh.texture = kMatteTex;
    } else {
      mesh.texture = static_cast<int>(scene.textures.size());
      scene.textures.push_back(
          make_texture(TextureStyle::kSpeckled, o.texture_seed + 101 * static_cast<uint32_t>(i)));
    }
    scene.turning.push_back(std::move(mesh));
  }

  if (o.platter_tilt_deg != 0) {
    for (Mesh& mesh : scene.turning) tilt(mesh, o.platter_tilt_deg);
  }

  // The static surroundings: they stay put while the platter turns.
  const float table_z = -(o.platter_thickness_mm + o.base_height_mm);
  const float far = 1500, wall_y = o.wall_distance_mm;
  Mesh base = make_cylinder(radius * 0.7f, table_z, -o.platter_thickness_mm);
  base.texture = kBaseTex;
  Mesh table = make_rectangle({-far, -far, table_z}, {2 * far, 0, 0}, {0, far + wall_y, 0}, 8, 1);
  table.texture = kTableTex;
  Mesh wall = make_rectangle({-far, wall_y, table_z}, {2 * far, 0, 0}, {0, 0, far}, 8, 0.5f);
  wall.texture = kWallTex;
  for (Mesh* m : {&base, &table, &wall}) {
    m->part = Part::kBackground;
    scene.fixed.push_back(std::move(*m));
  }

  for (const cv::Mat& t : scene.textures) scene.texture_mips.push_back(build_texture_mips(t));
  for (const auto& m : scene.turning) {
    for (const auto& p : m.positions) {
      scene.turning_radius_mm = std::max(scene.turning_radius_mm, p.head<2>().norm());
    }
  }
  return scene;
}

}  // namespace sim
