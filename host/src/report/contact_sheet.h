// The shots as the report shows them: each image made small (its longest side `long_side`
// pixels) with the outline of its mask drawn on it, as JPEG bytes, and how much of the frame the
// mask kept.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace report {

struct ShotTile {
  std::string jpeg;                     // empty when the image could not be decoded
  std::optional<double> mask_fraction;  // of the image's pixels, when it has a mask
  std::string problem;                  // why there is no picture
};

ShotTile make_tile(const std::filesystem::path& image,
                   const std::optional<std::filesystem::path>& mask, int long_side);

}  // namespace report
