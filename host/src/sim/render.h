// Software z-buffer rasterizer of the virtual scene. Written by hand because CI has no GPU and no
// GL context, and no packaged CPU renderer gives a depth and a label image beside the colours.
// Perspective-correct texture coordinates and normals, Lambertian shading, textures filtered to
// each pixel's footprint (mip chains, sim/render_texture.h) but no anti-aliasing of edges;
// rows are rendered in parallel bands with TBB, each band testing only the row spans of the
// triangles that reach it.
#pragma once

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "sim/scene.h"

namespace sim {

// A pinhole camera in COLMAP's conventions: x right, y down, z forward; the centre of the
// top-left pixel is at (0.5, 0.5), so the image centre is (width / 2, height / 2).
struct PinholeCamera {
  int width = 1280;
  int height = 960;
  double fx = 1400, fy = 1400, cx = 640, cy = 480;
  Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();

  // Pixel coordinates of a point in the camera frame (z > 0).
  Eigen::Vector2d project(const Eigen::Vector3d& p_camera) const;
  // The same intrinsics for an image scaled to width × height.
  PinholeCamera resized(int new_width, int new_height) const;
};

// The pose of a camera `distance_mm` from the platter's axis (on the world's -Y side) and
// `height_mm` above the platter's top, looking at the axis point `look_at_height_mm` high.
Eigen::Isometry3d turntable_camera_pose(double distance_mm, double height_mm,
                                        double look_at_height_mm);

// The platter frame in the world at a platter angle (degrees, counter-clockwise from above).
Eigen::Isometry3d world_from_platter(double angle_deg);

// Platter frame to camera frame: the image pose that SfM would find with the platter as world.
Eigen::Isometry3d camera_from_platter(const PinholeCamera& camera, double angle_deg);

// Where a point fixed to the platter (platter frame, mm) appears with the platter at angle_deg;
// false when it lies behind the camera.
bool project_platter_point(const PinholeCamera& camera, double angle_deg,
                           const Eigen::Vector3d& p_platter, Eigen::Vector2d* pixel);

struct RenderImage {
  cv::Mat colour;  // CV_32FC3, BGR in 0..255, before noise and quantisation
  cv::Mat labels;  // CV_8UC1, the Part each pixel shows
  cv::Mat depth;   // CV_32FC1, camera-frame z in mm, 0 where nothing is seen
};

// How the rasterizer finds a triangle's pixels: kSpans bins triangles into bands of rows and
// tests only each row's span of the triangle; kBoundingBox tests every pixel of its bounding box
// in every band (the earlier, slower walk: bench-simcam's baseline). Both draw the same image.
enum class Raster { kSpans, kBoundingBox };

// Renders the scene with the platter at `platter_angle_deg`.
RenderImage render(const Scene& scene, const PinholeCamera& camera, double platter_angle_deg,
                   Raster raster = Raster::kSpans);

}  // namespace sim
