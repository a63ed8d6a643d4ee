// The views of an undistorted dense workspace (what `colmap image_undistorter` writes: images/,
// sparse/ with PINHOLE cameras, stereo/): pinhole camera, pose, grey image, object mask, and the
// sparse points each one sees, which give the depth range and the neighbour choice.
#pragma once

#include <Eigen/Dense>
#include <opencv2/core.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace mvs {

struct View {
  std::string name;                 // as in the model, relative to images/
  Eigen::Matrix3f K;                // pinhole intrinsics, pixels
  Eigen::Matrix3f R;                // world to camera
  Eigen::Vector3f t;                // world to camera
  cv::Mat gray;                     // CV_32F, 0..1
  cv::Mat mask;                     // CV_8U, 0 background; empty: every pixel is object
  std::vector<uint64_t> point_ids;  // sparse points observed in this view

  int width() const { return gray.cols; }
  int height() const { return gray.rows; }
  Eigen::Vector3f center() const { return -R.transpose() * t; }
  // Pixel position and depth of a world point.
  Eigen::Vector3f project(const Eigen::Vector3f& world) const;
};

struct Workspace {
  std::filesystem::path root;  // the dense folder
  std::vector<View> views;
  std::vector<Eigen::Vector3f> points;             // sparse points, indexed by point_index
  std::vector<std::vector<uint32_t>> point_views;  // views observing each point
};

// The view at half the size (area-averaged grey, mask kept where most of a 2x2 block is object),
// with K moved so that pixel centres (integer coordinates here) keep their rays. For the coarse
// levels of the PatchMatch.
View half_size(const View& view);

// Reads <root>/sparse and <root>/images, and masks from <root>/masks/<name> when that folder
// exists (non-zero: object). Throws std::runtime_error naming what is missing or unreadable.
Workspace load_workspace(const std::filesystem::path& root);

}  // namespace mvs
