// The visual hull of a turntable scan: what every view's object mask allows. A Poisson surface
// closes itself over what no camera saw, and may bulge there beyond the object's outline; a
// vertex that some views see outside their object masks lies in space those views saw empty.
#pragma once

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <vector>

namespace mesh {

struct HullView {
  Eigen::Matrix<double, 3, 4> projection;  // the mesh's frame to homogeneous pixels (x, y, 1)
  cv::Mat mask;                            // CV_8U, 0: background
};

struct HullOptions {
  // The masks are grown by this fraction of their diagonal first: the silhouette's own pixels
  // mix object and backdrop, and the masks are made at a smaller size.
  double margin_fraction = 0.01;
  // A vertex is outside when at least this many views see it outside their grown mask: one
  // view's mask may miss a dark part of the object.
  int min_views = 2;
};

// For each point, whether it lies outside the visual hull. A point behind a camera or outside its
// image says nothing in that view.
std::vector<bool> outside_visual_hull(const std::vector<Eigen::Vector3f>& points,
                                      const std::vector<HullView>& views,
                                      const HullOptions& options);

}  // namespace mesh
