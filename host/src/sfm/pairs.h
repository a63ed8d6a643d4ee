// Which image pairs to match on a turntable, and which pair the mapper starts from. Images are
// indices into the scan's shots; angles are turntable angles in degrees.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "colmap/database.h"

namespace sfm {

using IndexPair = std::pair<size_t, size_t>;  // first < second

// Angles for shots whose angles are unknown: `count` shots evenly spaced over one turn.
std::vector<double> evenly_spaced_angles(size_t count);

// Smallest angle between two turntable angles, in [0, 180].
double angle_between_deg(double a_deg, double b_deg);

// Widest gap between angles next to each other round the turn, in (0, 360]; 360 for fewer than
// two angles (or all the same).
double widest_gap_deg(const std::vector<double>& angles_deg);

// Each shot with its `neighbours` nearest shots on each side in ring order (sorted by angle and
// wrapping round, so the last shots pair with the first and the loop closes). Sorted, no repeats.
std::vector<IndexPair> turntable_pairs(const std::vector<double>& angles_deg, size_t neighbours);

// The mapper's first pair: the verified, non-degenerate pair with the most inliers among those
// whose angles differ by min_deg..max_deg (well apart, so the first points have depth); nullopt
// when there is none.
std::optional<IndexPair> choose_initial_pair(
    const std::vector<double>& angles_deg,
    const std::map<IndexPair, colmap::VerifiedPair>& verified, double min_deg, double max_deg);

}  // namespace sfm
