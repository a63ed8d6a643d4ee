// COLMAP's dense arrays (src/mvs/mat.h): depth maps (1 channel), normal maps (3 channels) and
// consistency data, as "width&height&channels&" followed by little-endian float32 values, channel
// by channel, each row-major. Written by hand: Debian's COLMAP ships no library.
#pragma once

#include <opencv2/core.hpp>

#include <filesystem>

namespace mvs {

// Writes a CV_32FC1 or CV_32FC3 matrix. Throws std::runtime_error when the file cannot be written
// and std::invalid_argument for another type.
void write_colmap_array(const cv::Mat& array, const std::filesystem::path& path);

// Reads a file written by COLMAP or write_colmap_array into CV_32FC(channels), channels 1..4.
// Throws std::runtime_error naming the file when it is missing, malformed or truncated.
cv::Mat read_colmap_array(const std::filesystem::path& path);

}  // namespace mvs
