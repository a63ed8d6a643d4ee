// Tracks: the keypoints of several shots that see one scene point, chained from the verified
// matches of image pairs (a union-find over (shot, keypoint)). A chain that reaches two keypoints
// of one shot is a mismatch somewhere and is dropped whole.
#pragma once

#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "sfm/pairs.h"

namespace sfm {

struct TrackView {
  size_t shot = 0;
  uint32_t keypoint = 0;
};

using Track = std::vector<TrackView>;  // sorted by shot, at least two

// Matches keyed by shot pair (first < second): (keypoint in the first shot, in the second).
using PairMatches = std::map<IndexPair, std::vector<std::pair<uint32_t, uint32_t>>>;

// Every track of two or more shots, in a fixed order (by its first view).
std::vector<Track> build_tracks(const PairMatches& matches);

}  // namespace sfm
