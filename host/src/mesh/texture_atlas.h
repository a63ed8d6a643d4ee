// A texture for a mesh from its photographs: each triangle's picture is taken from the one view
// that sees it best (unoccluded, facing it squarely, sharpest there, as view_colors.h judges
// vertices) and copied into its own half of a small square cell of one atlas image. Written
// here: no Debian package builds an atlas from calibrated photographs (MVS-Texturing and OpenMVS
// are not packaged). A cell per face spends atlas space a chart packer would save, but keeps
// every face's texels from one view, with no seams to blend inside a face.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <vector>

#include "cloud/point_cloud.h"
#include "mesh/view_colors.h"

namespace mesh {

struct TexturedMesh {
  cloud::TriangleMesh mesh;         // as given (its vertex colours fill faces no view saw)
  std::vector<Eigen::Vector2f> uv;  // 3 per triangle in corner order; (0, 0) the atlas's top left
  cv::Mat atlas;                    // CV_8UC3, BGR
  size_t faces_from_views = 0;      // the others are their vertices' mean colour
};

struct AtlasOptions {
  int cell = 10;              // pixels a side; each cell holds two faces
  double min_facing = 0.3;    // cosine between the face's normal and the ray to the camera
  double depth_slack = 0.01;  // a face is seen when its centre is within this share of the depth
};

TexturedMesh texture_atlas(const cloud::TriangleMesh& mesh, const std::vector<ColorView>& views,
                           const AtlasOptions& options = {});

}  // namespace mesh
