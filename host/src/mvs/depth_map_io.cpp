#include "mvs/depth_map_io.h"

#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "a little-endian host is assumed");

namespace mvs {

void write_colmap_array(const cv::Mat& array, const std::filesystem::path& path) {
  if (array.depth() != CV_32F || (array.channels() != 1 && array.channels() != 3)) {
    throw std::invalid_argument("write_colmap_array: CV_32FC1 or CV_32FC3 expected");
  }
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  out << array.cols << '&' << array.rows << '&' << array.channels() << '&';
  std::vector<cv::Mat> planes;
  cv::split(array, planes);
  for (const cv::Mat& plane : planes) {
    for (int r = 0; r < plane.rows; ++r) {
      out.write(reinterpret_cast<const char*>(plane.ptr<float>(r)),
                static_cast<std::streamsize>(plane.cols * sizeof(float)));
    }
  }
  out.close();  // the last buffer reaches the disk here, and may not fit
  if (!out) throw std::runtime_error("writing " + path.string() + " failed (disk full?)");
}

cv::Mat read_colmap_array(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("COLMAP array " + path.string() + " cannot be opened");
  int size[3] = {0, 0, 0};
  for (int& value : size) {
    char amp = 0;
    if (!(in >> value) || !in.get(amp) || amp != '&') {
      throw std::runtime_error("COLMAP array " + path.string() + " has no width&height&channels&");
    }
  }
  const int width = size[0], height = size[1], channels = size[2];
  if (width <= 0 || height <= 0 || channels < 1 || channels > 4 || width > 100000 ||
      height > 100000) {
    throw std::runtime_error("COLMAP array " + path.string() + " has a bad size " +
                             std::to_string(width) + "x" + std::to_string(height) + "x" +
                             std::to_string(channels));
  }
  std::vector<cv::Mat> planes(channels);
  for (cv::Mat& plane : planes) {
    plane.create(height, width, CV_32F);
    if (!in.read(reinterpret_cast<char*>(plane.ptr<float>()),
                 static_cast<std::streamsize>(plane.total() * sizeof(float)))) {
      throw std::runtime_error("COLMAP array " + path.string() + " is truncated");
    }
  }
  cv::Mat array;
  cv::merge(planes, array);
  return array;
}

}  // namespace mvs
