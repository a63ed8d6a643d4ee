#include "util/progress_bar.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace util {

std::string progress_bar(size_t done, size_t total, int width) {
  const size_t filled = total > 0 ? std::min(done, total) * size_t(width) / total : size_t(width);
  return "[" + std::string(filled, '#') + std::string(size_t(width) - filled, '-') + "]";
}

std::string clock_time(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char text[32];
  std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
  return text;
}

}  // namespace util
