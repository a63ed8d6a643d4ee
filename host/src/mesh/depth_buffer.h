// A mesh's depth as one camera sees it, for telling which views see a vertex. Written here: the
// project's libraries draw no depth (OpenCV fills polygons flat, PCL renders through VTK and a
// display), and a z-buffer over a triangle list is a short loop.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "cloud/point_cloud.h"

namespace mesh {

// CV_32F, `height` x `width`: at each pixel centre the camera depth (the third homogeneous
// coordinate of `projection` times the point) of the nearest triangle, +inf where none is seen.
// Triangles with a corner behind the camera are skipped. With `faces`, also the index of that
// nearest triangle per pixel (CV_32S, -1 where none), for shading.
cv::Mat depth_buffer(const cloud::TriangleMesh& mesh, const Eigen::Matrix<double, 3, 4>& projection,
                     int width, int height, cv::Mat* faces = nullptr);

}  // namespace mesh
