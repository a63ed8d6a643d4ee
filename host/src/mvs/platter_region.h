// The turntable's platter as the dense stage knows it before matching: its top (the machine's
// geometry, refined on the sparse points) and the working volume above it, an upright cylinder
// around the axis that holds the object. A pixel whose ray meets the top within the platter
// without passing through the working volume sees nothing but the platter: PatchMatch does not
// match it and fusion gets no depth from it. It keeps the plane's depth as a hypothesis for its
// neighbours, though: the platter seen through a gap of the object (between a bunny's ears) is an
// island of pixels that would otherwise start from random depths alone and leave floaters.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <vector>

#include "cloud/platter_removal.h"
#include "mvs/view.h"

namespace mvs {

struct PlatterRegion {
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();  // on the axis, on the top (world)
  Eigen::Vector3f up = Eigen::Vector3f::UnitZ();     // unit, towards the cameras
  float platter_radius = 0;
  float volume_radius = 0;  // the working volume: around the axis, from the top up to
  float volume_height = 0;  // this height
};

struct PlatterRegionOptions {
  double object_growth = 1.15;   // the volume is the sparse object's extent times this,
  double object_margin_mm = 15;  // plus this
  // The object's sparse points: this far above the top at least, and the largest DBSCAN cluster
  // of those (eps automatic); at least min_object_points of them.
  double min_object_height_mm = 5;
  size_t cluster_min_points = 5;
  size_t min_object_points = 50;
  double quantile = 0.995;  // of their radius and height (outliers)
};

// The region from the sparse points and the machine's geometry: the top as cloud::
// remove_platter_at finds it among them, the volume from the object's points above it. Nothing
// (with `why` set) when the sparse points show no top near where the machine puts it, or too few
// object points above it.
std::optional<PlatterRegion> platter_region(const std::vector<Eigen::Vector3f>& sparse_points,
                                            const cloud::PlatterGeometry& geometry,
                                            const cloud::PlatterGeometryOptions& top_options,
                                            const PlatterRegionOptions& options, std::string* why);

// Per pixel of `view`: the depth at which its ray meets the platter's top when it sees nothing
// else (outside the working volume, within the platter), else 0. CV_32F, the view's size.
cv::Mat platter_only_depth(const View& view, const PlatterRegion& region);

}  // namespace mvs
