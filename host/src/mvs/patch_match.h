// PatchMatch multi-view stereo on the CPU (Bleyer et al. 2011; Galliani et al.'s red-black
// scheme, 2015; COLMAP's sparse window and plane propagation), written here because Debian's
// COLMAP refuses patch_match_stereo without CUDA and Debian has no other MVS. Each pixel of the
// reference view holds a depth and a normal: a small plane whose homography maps the pixel's
// window into each source view, scored by NCC. Coarse to fine: the search runs on a half- or
// quarter-size pyramid level first, and finer levels only refine what it found.
#pragma once

#include <opencv2/core.hpp>

#include <vector>

#include "mvs/platter_region.h"
#include "mvs/view.h"
#include "mvs/view_selection.h"

namespace mvs {

struct PatchMatchOptions {
  int window_radius = 4;      // window of (2r+1)^2 pixels...
  int window_step = 2;        // ...sampled every step pixels
  int iterations = 4;         // red-black sweeps at the coarsest level
  int fine_iterations = 2;    // sweeps at each finer level, started from the coarser result
  int coarsest_size = 320;    // halve the images while their longest side stays >= this; 0: never
  float max_cost = 0.5f;      // 1 - NCC above this is no match: the pixel gets no depth
  float min_texture = 1e-4f;  // window variance below this (0..1 grey) is too flat to match
  unsigned seed = 1;
};

struct DepthNormalMap {
  cv::Mat depth;              // CV_32F, z in the reference camera; 0: no depth
  cv::Mat normal;             // CV_32FC3, unit, reference camera frame, towards the camera
  cv::Mat cost;               // CV_32F, aggregated 1 - NCC
  size_t platter_pixels = 0;  // left to the platter's plane, not matched (platter_region.h)
};

// Depth and normal of every pixel of `ref` inside its mask, matched against `sources` (at most
// 16 are used, the first ones), but for the pixels that see only the `platter` (may be null).
// Multi-threaded (TBB) over the rows of each half-sweep.
DepthNormalMap patch_match(const View& ref, const std::vector<const View*>& sources,
                           const DepthRange& range, const PatchMatchOptions& options,
                           const PlatterRegion* platter = nullptr);

}  // namespace mvs
