#include "capture/shot_check.h"

#include <algorithm>
#include <csetjmp>
#include <cstddef>
#include <cstdio>  // jpeglib.h needs size_t and FILE declared first
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

// libjpeg directly rather than cv::imdecode: imdecode passes damaged data with a warning (the
// damaged part decoded grey) and always decodes at full size.
#include <jerror.h>
#include <jpeglib.h>

namespace capture {

namespace {

// The warnings libjpeg gives for damaged Huffman-coded data, which it decodes on regardless
// (arithmetic coding's warning exists only in some libjpeg builds; cameras do not use it).
bool damaged_data(int code) {
  switch (code) {
    case JWRN_EXTRANEOUS_DATA:
    case JWRN_HIT_MARKER:
    case JWRN_HUFF_BAD_CODE:
    case JWRN_JPEG_EOF:  // truncated: the end marker missing
    case JWRN_MUST_RESYNC:
    case JWRN_NOT_SEQUENTIAL:
      return true;
    default:
      return false;
  }
}

struct JpegError {
  jpeg_error_mgr manager;
  std::jmp_buf jump;
};

// libjpeg's error callback must not return: it jumps back into decode_jpeg_grey.
[[noreturn]] void jump_back(j_common_ptr info) {
  std::longjmp(reinterpret_cast<JpegError*>(info->err)->jump, 1);
}

// Warnings (level -1) about damaged data fail the decode; the rest are ignored.
void on_message(j_common_ptr info, int level) {
  if (level < 0 && damaged_data(info->err->msg_code)) jump_back(info);
}

// 1, 2, 4 or 8: the largest scale that keeps the long side at least kMeasuredLongSide.
unsigned scale_for(unsigned long_side) {
  unsigned scale = 1;
  while (scale < 8 && long_side / (2 * scale) >= static_cast<unsigned>(kMeasuredLongSide))
    scale *= 2;
  return scale;
}

// Decodes the grey (luma) channel of a JPEG, every scan line, at scale_for() its size.
// Returns the scale, 0 when the stream is damaged, -1 when it has no luma (CMYK).
int decode_jpeg_grey(const std::vector<uint8_t>& data, cv::Mat& grey, int& width, int& height) {
  jpeg_decompress_struct info;
  JpegError error;
  info.err = jpeg_std_error(&error.manager);
  error.manager.error_exit = jump_back;
  error.manager.emit_message = on_message;
  if (setjmp(error.jump)) {  // no object with a destructor lives between here and libjpeg's jump
    jpeg_destroy_decompress(&info);
    return 0;
  }
  jpeg_create_decompress(&info);
  jpeg_mem_src(&info, data.data(), static_cast<unsigned long>(data.size()));
  jpeg_read_header(&info, TRUE);
  if (info.jpeg_color_space != JCS_YCbCr && info.jpeg_color_space != JCS_GRAYSCALE) {
    jpeg_destroy_decompress(&info);
    return -1;
  }
  width = static_cast<int>(info.image_width);
  height = static_cast<int>(info.image_height);
  info.out_color_space = JCS_GRAYSCALE;  // the chroma is entropy-decoded but not transformed
  info.scale_num = 1;
  info.scale_denom = scale_for(std::max(info.image_width, info.image_height));
  jpeg_start_decompress(&info);
  grey.create(static_cast<int>(info.output_height), static_cast<int>(info.output_width), CV_8UC1);
  while (info.output_scanline < info.output_height) {
    JSAMPROW row = grey.ptr(static_cast<int>(info.output_scanline));
    jpeg_read_scanlines(&info, &row, 1);
  }
  jpeg_finish_decompress(&info);  // reads on to the end marker
  const int scale = static_cast<int>(info.scale_denom);
  jpeg_destroy_decompress(&info);
  return scale;
}

}  // namespace

ShotQuality measure_shot(const std::vector<uint8_t>& encoded) {
  ShotQuality quality;
  cv::Mat grey;
  const bool jpeg = encoded.size() >= 2 && encoded[0] == 0xFF && encoded[1] == 0xD8;
  const int scale = jpeg ? decode_jpeg_grey(encoded, grey, quality.width, quality.height) : -1;
  if (scale == 0) return quality;
  if (scale < 0) {
    if (encoded.empty()) return quality;
    grey = cv::imdecode(encoded, cv::IMREAD_GRAYSCALE);
    if (grey.empty()) return quality;
    quality.width = grey.cols;
    quality.height = grey.rows;
  }
  quality.decoded = true;
  quality.scale = std::max(scale, 1);
  cv::Mat laplacian;
  cv::Laplacian(grey, laplacian, CV_16S);  // exact: 8-bit input gives at most ±1020
  cv::Scalar mean, deviation;
  cv::meanStdDev(laplacian, mean, deviation);
  quality.sharpness = deviation[0] * deviation[0];
  // One histogram gives both the mean level and the clipped pixels.
  cv::Mat histogram;
  const int channels[] = {0};
  const int bins[] = {256};
  const float range[] = {0, 256};
  const float* ranges[] = {range};
  cv::calcHist(&grey, 1, channels, cv::Mat(), histogram, 1, bins, ranges);
  double sum = 0, clipped = 0;
  for (int level = 0; level < 256; ++level) {
    const double count = histogram.at<float>(level);
    sum += level * count;
    if (level <= 2 || level >= 253) clipped += count;
  }
  const double pixels = static_cast<double>(grey.total());
  quality.mean_level = sum / pixels;
  quality.clipped_fraction = clipped / pixels;
  return quality;
}

std::optional<std::string> ShotChecker::problem(const ShotQuality& q) const {
  std::ostringstream why;
  if (!q.decoded) return std::string("the image does not decode");
  if (q.mean_level < policy_.min_level || q.mean_level > policy_.max_level) {
    why << "exposure out of range: mean level " << q.mean_level << " not in " << policy_.min_level
        << ".." << policy_.max_level;
    return why.str();
  }
  if (q.clipped_fraction > policy_.max_clipped) {
    why << "exposure clipped: " << 100 * q.clipped_fraction << "% of the pixels black or white";
    return why.str();
  }
  const double median = running_median();
  if (median > 0 && q.sharpness < policy_.min_sharpness_ratio * median) {
    why << "blurred: sharpness " << q.sharpness << " below " << policy_.min_sharpness_ratio
        << " x the running median " << median;
    return why.str();
  }
  return std::nullopt;
}

double ShotChecker::running_median() const {
  if (accepted_.empty()) return 0;
  std::vector<double> sorted = accepted_;
  const auto middle = sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2);
  std::nth_element(sorted.begin(), middle, sorted.end());
  return *middle;
}

}  // namespace capture
