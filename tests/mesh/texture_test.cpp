// The texture atlas: each face's picture from the view that sees it best, its corners' places in
// the atlas, and the faces no view sees filled with their own colour.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "mesh/texture_atlas.h"

namespace {

// A 100 x 100 mm square at z = 0 in two faces, counter-clockwise from above (+z), and one more
// face beside it turned away from the camera.
cloud::TriangleMesh square_and_a_back_face() {
  cloud::TriangleMesh m;
  m.vertices = {{0, 0, 0},   {100, 0, 0}, {100, 100, 0}, {0, 100, 0},
                {200, 0, 0}, {300, 0, 0}, {200, 100, 0}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}, {4, 6, 5}};
  m.colors.assign(m.vertices.size(), {10, 200, 30});
  return m;
}

// A camera 500 mm above (0..100 square filling pixels 100..300 of a 400 x 400 image), looking down:
// the image's left half (x < 200) red, its right half blue.
mesh::ColorView camera_above() {
  mesh::ColorView view;
  // At z = 0: x_pixel = 100 + 2 x, y_pixel = 300 - 2 y (the image's rows run down), depth 500 - z.
  view.projection << 2 * 500, 0, -100, 100 * 500, 0, -2 * 500, -100, 300 * 500, 0, 0, -1, 500;
  view.image = cv::Mat(400, 400, CV_8UC3, cv::Scalar(255, 0, 0));     // blue (BGR)
  view.image(cv::Rect(0, 0, 200, 400)).setTo(cv::Scalar(0, 0, 255));  // red
  cv::GaussianBlur(view.image, view.image, {3, 3}, 0);                // some sharpness to score
  return view;
}

TEST(TextureAtlas, EachFaceTakesItsPictureFromTheViewThatSeesIt) {
  const cloud::TriangleMesh mesh = square_and_a_back_face();
  const mesh::ColorView view = camera_above();
  // The camera's y axis runs down the image while the mesh's runs up it: check the projection
  // puts the square where the comment says.
  const Eigen::Vector3d corner = view.projection * Eigen::Vector4d(100, 0, 0, 1);
  ASSERT_NEAR(corner.x() / corner.z(), 300, 1e-9);
  ASSERT_NEAR(corner.y() / corner.z(), 300, 1e-9);

  const mesh::TexturedMesh t = mesh::texture_atlas(mesh, {view});
  EXPECT_EQ(t.faces_from_views, 2u);  // the face turned away is seen by no view
  ASSERT_EQ(t.uv.size(), 9u);
  for (const Eigen::Vector2f& uv : t.uv) {
    EXPECT_GE(uv.x(), 0);
    EXPECT_LE(uv.x(), 1);
    EXPECT_GE(uv.y(), 0);
    EXPECT_LE(uv.y(), 1);
  }
  // The atlas at a point of a face, through the face's corners' places, is the photograph at
  // the same point of the face.
  const auto atlas_at = [&](size_t face, Eigen::Vector3f w) {
    const Eigen::Vector2f uv =
        w[0] * t.uv[3 * face] + w[1] * t.uv[3 * face + 1] + w[2] * t.uv[3 * face + 2];
    return t.atlas.at<cv::Vec3b>(int(uv.y() * t.atlas.rows), int(uv.x() * t.atlas.cols));
  };
  // Face 0 (0,0)-(100,0)-(100,100): near (90, 10) it lies at pixel (280, 280), blue; face 1
  // (0,0)-(100,100)-(0,100): near (10, 90), pixel (120, 120), red.
  const cv::Vec3b blue = atlas_at(0, {0.1f, 0.8f, 0.1f});
  const cv::Vec3b red = atlas_at(1, {0.1f, 0.1f, 0.8f});
  EXPECT_GT(blue[0], 200);
  EXPECT_LT(blue[2], 50);
  EXPECT_GT(red[2], 200);
  EXPECT_LT(red[0], 50);
  // The unseen face has its vertices' colour (RGB 10, 200, 30 as BGR).
  EXPECT_EQ(atlas_at(2, {0.34f, 0.33f, 0.33f}), cv::Vec3b(30, 200, 10));
}

TEST(TextureAtlas, OccludedFacesAreNotTexturedFromTheViewThatCannotSeeThem) {
  cloud::TriangleMesh mesh = square_and_a_back_face();
  mesh.triangles.pop_back();
  // A roof 100 mm above the square (pixels 75..375 at its height) hides it from the camera.
  const int first = int(mesh.vertices.size());
  for (const Eigen::Vector3f& v :
       {Eigen::Vector3f(-10, -10, 100), Eigen::Vector3f(110, -10, 100),
        Eigen::Vector3f(110, 110, 100), Eigen::Vector3f(-10, 110, 100)}) {
    mesh.vertices.push_back(v);
    mesh.colors.push_back({1, 2, 3});
  }
  mesh.triangles.emplace_back(first, first + 1, first + 2);
  mesh.triangles.emplace_back(first, first + 2, first + 3);
  const mesh::TexturedMesh t = mesh::texture_atlas(mesh, {camera_above()});
  EXPECT_EQ(t.faces_from_views, 2u);  // the roof's two faces only
}

}  // namespace
