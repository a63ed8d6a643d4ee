// The virtual turntable's scene: objects and the platter, which turn, in the platter frame; the
// backdrop, the table and the platter's base, which do not, in the world frame; textures; light.
//
// Frames (millimetres): world has its origin at the centre of the platter's top surface, Z up;
// the platter frame equals the world frame at platter angle 0 and turns about Z, counter-clockwise
// seen from above for positive angles.
#pragma once

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "sim/render_texture.h"

namespace sim {

// What a pixel shows; the renderer's label image uses these values.
enum class Part : uint8_t { kNothing = 0, kBackground = 1, kPlatter = 2, kObject = 3 };

// A triangle mesh with per-vertex normals and per-corner texture coordinates (in texels).
struct Mesh {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;    // one per position
  std::vector<Eigen::Vector3i> triangles;  // indices into positions
  std::vector<Eigen::Vector2f> corner_uv;  // three per triangle
  int texture = 0;                         // index into Scene::textures
  Part part = Part::kObject;

  // Appends a triangle whose corners carry the given texture coordinates.
  void add_triangle(int a, int b, int c, const Eigen::Vector2f& ua, const Eigen::Vector2f& ub,
                    const Eigen::Vector2f& uc);
  // Appends another mesh's geometry (its texture and part are ignored).
  void append(const Mesh& other);
  // Recomputes the vertex normals as area-weighted means of the face normals.
  void compute_normals();
  // Axis-aligned bounds of the positions.
  Eigen::AlignedBox3f bounds() const;
};

// Ambient light plus one directional light, fixed in the world (the object turns under it).
struct Light {
  Eigen::Vector3f to_light = Eigen::Vector3f(-0.45f, -1.0f, 1.25f).normalized();
  float ambient = 0.38f;
  float diffuse = 0.72f;
};

struct Scene {
  std::vector<cv::Mat> textures;  // CV_8UC3 BGR, repeating
  // build_texture_mips of each texture, made once by build_scene; the renderer builds its own
  // for a texture that is not (or no longer) the level 0 of its entry here.
  std::vector<TextureMips> texture_mips;
  std::vector<Mesh> turning;  // platter frame
  std::vector<Mesh> fixed;    // world frame
  Light light;
  float turning_radius_mm = 0;  // largest distance of turning geometry from the axis

  // The objects (Part::kObject) of the turning meshes merged into one mesh, platter frame.
  Mesh object_mesh() const;
};

// Built-in objects.
enum class ObjectKind { kBunny, kVase, kBox, kBall, kPlain };

// Parses "bunny", "vase", "box", "ball", "plain"; throws std::invalid_argument naming the
// choices.
ObjectKind parse_object_kind(const std::string& name);

struct PlacedObject {
  ObjectKind kind = ObjectKind::kBunny;
  Eigen::Vector2f offset_mm = Eigen::Vector2f::Zero();  // position on the platter
  float yaw_deg = 0;                                    // turn about the platter's axis
  float scale = 1;                                      // of its built-in size
};

struct SceneOptions {
  std::vector<PlacedObject> objects{PlacedObject{}};
  std::filesystem::path bunny_ply;  // needed when an object is the bunny
  float bunny_height_mm = 120;
  float platter_diameter_mm = 260;  // machine profile [platter] diameter_mm
  float platter_thickness_mm = 12;
  // The platter mounted crooked: its top leans this far off the rotation axis (about its x
  // axis), so it and everything on it wobble as it turns.
  float platter_tilt_deg = 0;
  bool printed_platter = false;  // a printed, high-contrast pattern instead of the rubber mat
  float base_height_mm = 30;     // fixed pedestal between the table and the platter
  float wall_distance_mm = 420;  // backdrop behind the axis, opposite the camera
  uint32_t texture_seed = 1;
};

// Builds the scene; throws std::runtime_error when the bunny PLY cannot be read.
Scene build_scene(const SceneOptions& options);

}  // namespace sim
