#include "sfm/masks.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sfm {
namespace fs = std::filesystem;

namespace {

cv::Mat ellipse_kernel(int size) {
  size = std::max(1, size) | 1;
  return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(size, size));
}

// Fills the background regions that do not touch the image border (holes in the object).
void fill_holes(cv::Mat& mask) {
  cv::Mat outside;
  cv::copyMakeBorder(mask, outside, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  cv::floodFill(outside, cv::Point(0, 0), 255);
  const cv::Mat holes = ~outside(cv::Rect(1, 1, mask.cols, mask.rows));
  mask |= holes;
}

// Drops connected parts smaller than `min_area` pixels.
void remove_specks(cv::Mat& mask, int min_area) {
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8);
  for (int label = 1; label < count; ++label) {
    if (stats.at<int>(label, cv::CC_STAT_AREA) < min_area) mask.setTo(0, labels == label);
  }
}

struct LoadedImage {
  cv::Mat small;
  cv::Size full_size;
};

LoadedImage load_small(const fs::path& path, int working_side) {
  const cv::Mat image = cv::imread(path.string(), cv::IMREAD_COLOR);
  if (image.empty()) throw std::runtime_error(path.string() + ": cannot be decoded as an image");
  const double scale =
      std::min(1.0, working_side / static_cast<double>(std::max(image.cols, image.rows)));
  LoadedImage loaded{image, image.size()};
  if (scale < 1.0) cv::resize(image, loaded.small, cv::Size(), scale, scale, cv::INTER_AREA);
  return loaded;
}

void write_mask(const cv::Mat& mask, const cv::Size& full_size, const fs::path& out) {
  cv::Mat full;
  cv::resize(mask, full, full_size, 0, 0, cv::INTER_NEAREST);
  fs::create_directories(out.parent_path());
  if (!cv::imwrite(out.string(), full)) throw std::runtime_error(out.string() + ": cannot write");
}

}  // namespace

cv::Mat temporal_median(const std::vector<cv::Mat>& images) {
  if (images.empty()) throw std::invalid_argument("temporal median of no images");
  for (const cv::Mat& image : images) {
    if (image.size() != images[0].size() || image.type() != images[0].type() ||
        image.depth() != CV_8U || !image.isContinuous()) {
      throw std::invalid_argument("temporal median needs continuous 8-bit images of one size");
    }
  }
  cv::Mat median(images[0].size(), images[0].type());
  const size_t values = images[0].total() * images[0].elemSize();
  std::vector<uint8_t> stack(images.size());
  const size_t middle = images.size() / 2;
  for (size_t v = 0; v < values; ++v) {
    for (size_t i = 0; i < images.size(); ++i) stack[i] = images[i].data[v];
    std::nth_element(stack.begin(), stack.begin() + static_cast<long>(middle), stack.end());
    median.data[v] = stack[middle];
  }
  return median;
}

// Per pixel, the largest difference over the channels.
cv::Mat largest_difference(const cv::Mat& image, const cv::Mat& background) {
  if (image.size() != background.size() || image.type() != background.type()) {
    throw std::invalid_argument("object mask: image and background differ in size or type");
  }
  cv::Mat difference;
  cv::absdiff(image, background, difference);
  cv::Mat largest = difference.reshape(1, static_cast<int>(difference.total()));
  cv::reduce(largest, largest, 1, cv::REDUCE_MAX);
  return largest.reshape(1, image.rows);
}

cv::Mat object_mask(const cv::Mat& image, const cv::Mat& background, const MaskOptions& options) {
  cv::Mat mask = largest_difference(image, background) > options.threshold;

  const double diagonal = std::hypot(image.cols, image.rows);
  cv::morphologyEx(mask, mask, cv::MORPH_OPEN, ellipse_kernel(3));
  remove_specks(mask, static_cast<int>(1e-4 * image.total()) + 1);
  cv::morphologyEx(mask, mask, cv::MORPH_CLOSE,
                   ellipse_kernel(static_cast<int>(options.close_fraction * diagonal)));
  fill_holes(mask);
  cv::dilate(mask, mask, ellipse_kernel(static_cast<int>(options.grow_fraction * diagonal)));
  return mask;
}

cv::Mat without_still_background(const cv::Mat& mask, const cv::Mat& image,
                                 const cv::Mat& background, const MaskOptions& options) {
  cv::Mat still = (largest_difference(image, background) <= options.still_threshold) & mask;
  cv::morphologyEx(still, still, cv::MORPH_OPEN, ellipse_kernel(3));
  remove_specks(still, static_cast<int>(options.min_still_fraction * double(image.total())) + 1);
  return mask & ~still;
}

MaskSummary write_masks(const fs::path& image_dir, const std::vector<std::string>& names,
                        const std::optional<fs::path>& background, const fs::path& mask_dir,
                        const MaskOptions& options, const std::optional<fs::path>& dense_mask_dir) {
  std::vector<LoadedImage> images;
  for (const std::string& name : names) {
    images.push_back(load_small(image_dir / name, options.working_side));
    if (images.back().full_size != images.front().full_size) {
      throw std::runtime_error((image_dir / name).string() + " differs in size from " +
                               (image_dir / names.front()).string());
    }
  }
  MaskSummary summary;
  cv::Mat reference;
  if (background) {
    LoadedImage empty = load_small(*background, options.working_side);
    if (empty.full_size != images.front().full_size) {
      throw std::runtime_error(background->string() + " differs in size from the scan's images");
    }
    reference = empty.small;
    summary.background_source = "background photo " + background->string();
  } else {
    std::vector<cv::Mat> smalls;
    for (const LoadedImage& image : images) smalls.push_back(image.small);
    reference = temporal_median(smalls);
    summary.background_source = "temporal median of " + std::to_string(names.size()) + " images";
  }

  for (size_t i = 0; i < names.size(); ++i) {
    cv::Mat mask = object_mask(images[i].small, reference, options);
    const double kept = cv::countNonZero(mask) / static_cast<double>(mask.total());
    if (kept < options.min_kept_fraction) {
      summary.untrusted.push_back(names[i]);
      mask.setTo(255);
    }
    summary.mean_kept_fraction += (kept < options.min_kept_fraction ? 1.0 : kept) / names.size();
    write_mask(mask, images[i].full_size, mask_dir / (names[i] + ".png"));
    if (dense_mask_dir) {
      const cv::Mat dense =
          kept < options.min_kept_fraction
              ? mask
              : without_still_background(mask, images[i].small, reference, options);
      write_mask(dense, images[i].full_size, *dense_mask_dir / (names[i] + ".png"));
    }
  }
  return summary;
}

}  // namespace sfm
