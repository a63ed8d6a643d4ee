#include <gtest/gtest.h>

#include "sim/render.h"
#include "sim/scene.h"

TEST(Render, Smoke) {
  sim::SceneOptions o;
  o.objects = {sim::PlacedObject{sim::ObjectKind::kVase}};
  const sim::Scene scene = sim::build_scene(o);
  sim::PinholeCamera cam;
  cam.world_from_camera = sim::turntable_camera_pose(450, 120, 60);
  const auto img = sim::render(scene, cam, 0);
  EXPECT_GT(cv::countNonZero(img.labels == 3), 1000);
}
