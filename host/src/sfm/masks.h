// Object masks for feature extraction. On a turntable the background stands still while the
// object turns, so a pixel belongs to the background when it looks the same as in the empty-platter
// photo, or, without one, as the per-pixel median over the whole scan. COLMAP ignores features
// where its mask (<image name>.png) is 0.
#pragma once

#include <opencv2/core.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sfm {

struct MaskOptions {
  int working_side = 1024;       // masks are computed at this longest side, then scaled up
  int threshold = 30;            // grey-level difference (largest over the channels) that is object
  double close_fraction = 0.03;  // closing kernel, fraction of the image diagonal
  // Final dilation. None by default: features on the silhouette mix object and backdrop and do
  // not stay on one surface point as the object turns (templeSparseRing, 21 runs: rotation error
  // 0.31-0.47° max ungrown, 0.36-0.58° with 1 % of the diagonal).
  double grow_fraction = 0;
  double min_kept_fraction = 0.005;  // a mask keeping less than this is not trusted
  // The dense stage's masks leave out what the closing and the hole filling added of the still
  // background: seen through a gap of the object (between a bunny's ears) it matches itself
  // perfectly in every view at the depth where its ray crosses the rotation axis, and would be
  // fused there. Still: within this grey-level difference of the background, in parts of at
  // least this share of the image (smaller ones are the object's texture by chance).
  int still_threshold = 16;
  double min_still_fraction = 1e-4;
};

// Per-pixel, per-channel median of images of one size and type (8-bit). Throws on a mismatch.
cv::Mat temporal_median(const std::vector<cv::Mat>& images);

// 255 where `image` differs from `background` (the object), 0 elsewhere; cleaned up: small specks
// removed, parts joined, holes filled, grown by grow_fraction. Same size as the inputs.
cv::Mat object_mask(const cv::Mat& image, const cv::Mat& background, const MaskOptions& options);

struct MaskSummary {
  std::string background_source;       // "background photo <path>" or "temporal median of N images"
  double mean_kept_fraction = 0;       // share of the image that the masks keep, averaged
  std::vector<std::string> untrusted;  // images whose mask kept almost nothing: written all-keep
};

// `mask` less the still background inside it (MaskOptions::still_threshold): the dense stage's.
cv::Mat without_still_background(const cv::Mat& mask, const cv::Mat& image,
                                 const cv::Mat& background, const MaskOptions& options);

// Writes <mask_dir>/<name>.png for each image name (relative to image_dir), and the dense
// stage's (without_still_background) to <dense_mask_dir>/<name>.png when given. Throws
// std::runtime_error naming an image that cannot be decoded or differs in size.
MaskSummary write_masks(const std::filesystem::path& image_dir,
                        const std::vector<std::string>& names,
                        const std::optional<std::filesystem::path>& background,
                        const std::filesystem::path& mask_dir, const MaskOptions& options,
                        const std::optional<std::filesystem::path>& dense_mask_dir = std::nullopt);

}  // namespace sfm
