// The pieces of a progress line on a terminal: the bar and the time left.
#pragma once

#include <cstddef>
#include <string>

namespace util {

// "[#####-----]", `width` characters between the brackets, `done` of `total` filled.
std::string progress_bar(size_t done, size_t total, int width = 30);

// Seconds as "m:ss" (negative ones as 0:00).
std::string clock_time(double seconds);

}  // namespace util
