// Colour per vertex from the photographs: each vertex takes the colours of the few views that see
// it best (facing it squarely, and sharpest there, so that a shot blurred by the platter's motion
// loses to a still one), weighted by how well. The cloud's colours (vertex_colors.h) are fused
// from every view that matched, facing or not; these come from the best ones only.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <vector>

#include "cloud/point_cloud.h"

namespace mesh {

struct ColorView {
  Eigen::Matrix<double, 3, 4> projection;  // the mesh's frame to homogeneous pixels
  cv::Mat image;                           // CV_8UC3, BGR as OpenCV reads it
};

struct ViewColorOptions {
  size_t best_views = 3;      // the colours of this many views are blended
  double min_facing = 0.3;    // cosine between the vertex's normal and the ray to the camera
  double depth_slack = 0.01;  // a vertex is seen when within this share of the nearest depth
};

// The local sharpness of a photograph (CV_32F): the Laplacian's magnitude averaged over 7x7
// pixels. A shot blurred by the platter's motion scores low where a still one scores high.
cv::Mat image_sharpness(const cv::Mat& bgr);

// Sets the colour of each vertex that some view sees (in front of it, unoccluded in the mesh's
// own depth, facing it) from the best views; the others keep theirs (mesh.colors is filled with
// grey first when empty). Returns how many vertices were coloured from the views.
size_t color_from_views(cloud::TriangleMesh& mesh, const std::vector<ColorView>& views,
                        const ViewColorOptions& options = {});

}  // namespace mesh
