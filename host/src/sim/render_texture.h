// Texture lookups for the renderer, filtered to the pixel's footprint. A camera pixel integrates
// the light over its area; sampling a texture finer than the pixels at one point per pixel
// aliases instead, and the aliased patterns do not move with the surface as it turns (the
// 640x480 simulator scan's SfM angles: 1.1° max error point-sampled, 0.84-0.92° filtered so,
// 0.3-0.6° with 2x-4x supersampling, which also smooths edges). So each texture has a mip chain
// of halved copies and a lookup blends the two levels around the footprint's size.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <vector>

namespace sim {

// The texture (level 0, sharing its pixels), then copies halved with a Gaussian (cv::pyrDown,
// wrapping round as the texture repeats), down to 8 texels on the shorter side.
using TextureMips = std::vector<cv::Mat>;
TextureMips build_texture_mips(const cv::Mat& texture);

// Bilinear, repeating lookup of a CV_8UC3 texture at (u, v) in texels (texel centres at +0.5).
Eigen::Vector3f sample_bilinear(const cv::Mat& texture, float u, float v);

// Lookup at (u, v) (level-0 texels) for a pixel that spans `footprint` texels: trilinear
// between the levels around log2(footprint); bilinear on level 0 when footprint <= 1.
Eigen::Vector3f sample_footprint(const TextureMips& mips, float u, float v, float footprint);

}  // namespace sim
