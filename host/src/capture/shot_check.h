// Checks one captured image before it is kept: it decodes without damage, it is sharp enough
// against the scan's running median (variance of the Laplacian), and it is neither too dark nor
// too bright.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace capture {

struct ShotQuality {
  bool decoded = false;
  int width = 0;  // of the image
  int height = 0;
  int scale = 1;                // measured at 1/scale of its size (see measure_shot)
  double sharpness = 0;         // variance of the Laplacian of the grey image
  double mean_level = 0;        // mean grey level, 0..255
  double clipped_fraction = 0;  // pixels at 0..2 or 253..255
};

// The smallest long side an image is measured at: a JPEG of at least twice this is decoded at
// 1/2, 1/4 or 1/8 of its size (libjpeg's scaled IDCT), the whole stream still entropy-decoded.
constexpr int kMeasuredLongSide = 960;

// Decodes the image and measures it. A JPEG counts as decoded only when its whole stream is
// undamaged (libjpeg's corrupt-data warnings and a missing end marker fail it); other formats go
// through OpenCV.
ShotQuality measure_shot(const std::vector<uint8_t>& encoded);

struct CheckPolicy {
  double min_sharpness_ratio = 0.5;
  double min_level = 20;
  double max_level = 235;
  double max_clipped = 0.25;
};

class ShotChecker {
 public:
  explicit ShotChecker(CheckPolicy policy) : policy_(policy) {}
  // Why this shot must be taken again, or nullopt when it is good.
  std::optional<std::string> problem(const ShotQuality& quality) const;
  // Records an accepted shot's sharpness in the running median.
  void accept(double sharpness) { accepted_.push_back(sharpness); }
  // Median sharpness of the accepted shots; 0 before the first.
  double running_median() const;

 private:
  CheckPolicy policy_;
  std::vector<double> accepted_;
};

}  // namespace capture
