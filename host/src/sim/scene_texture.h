// Procedural colour textures for the virtual scene: deterministic from a seed, band-limited to a
// few texels so that they give SIFT no unstable features (the renderer also filters them to each
// pixel's footprint, sim/render_texture.h, as they are finer than the pixels at 640x480).
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>

namespace sim {

// Size of one texel on a surface, in millimetres (texture coordinates are in texels).
constexpr float kTexelMm = 0.4f;

enum class TextureStyle {
  kSpeckled,    // objects: overlapping coloured blobs, strokes and fine grain
  kRubberMat,   // the platter: dark mat with light dots and rings
  kPosters,     // the backdrop: rectangles, letters and blobs, like a cluttered wall
  kFeatureMat,  // a printed platter: random dark dots and strokes on paper, as scanning mats carry
  kWood,        // the table: streaks along one direction
  kMatte,       // the low-texture object: one colour, barely any variation
  kFlatWhite,   // exactly uniform white, for geometric tests
};

// A square CV_8UC3 (BGR) texture of `size` texels; the same style and seed give the same image.
cv::Mat make_texture(TextureStyle style, uint32_t seed, int size = 1024);

}  // namespace sim
