// Scenes and cameras shared by the virtual camera tests.
#pragma once

#include <opencv2/core.hpp>

#include <cstdlib>
#include <filesystem>
#include <map>

#include "sim/render.h"
#include "sim/scene.h"

namespace simcam_test {

// The camera of the default machine profile at a reduced resolution (fast tests).
inline sim::PinholeCamera test_camera(int width = 640, int height = 480) {
  sim::PinholeCamera c;
  c.width = width;
  c.height = height;
  c.fx = c.fy = 1400.0 * width / 1280;
  c.cx = width / 2.0;
  c.cy = height / 2.0;
  c.world_from_camera = sim::turntable_camera_pose(450, 120, 70);
  return c;
}

// One object at the centre of the platter; built once per kind (textures take a while).
inline const sim::Scene& scene_with(sim::ObjectKind kind) {
  static std::map<sim::ObjectKind, sim::Scene> scenes;
  auto found = scenes.find(kind);
  if (found == scenes.end()) {
    sim::SceneOptions o;
    o.objects = {sim::PlacedObject{kind}};
    found = scenes.emplace(kind, sim::build_scene(o)).first;
  }
  return found->second;
}

inline std::filesystem::path bunny_path() {
  return std::filesystem::path(SCANNER_PROJECT_DATA_DIR) / "meshes" / "bunny.ply";
}

}  // namespace simcam_test
