#include "sfm/tracks.h"

#include <algorithm>
#include <unordered_map>

namespace sfm {
namespace {

uint64_t key_of(size_t shot, uint32_t keypoint) {
  return (static_cast<uint64_t>(shot) << 32) | keypoint;
}

class UnionFind {
 public:
  size_t add() {
    parent_.push_back(parent_.size());
    return parent_.size() - 1;
  }
  size_t find(size_t i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void join(size_t a, size_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<size_t> parent_;
};

}  // namespace

std::vector<Track> build_tracks(const PairMatches& matches) {
  std::unordered_map<uint64_t, size_t> node_of;
  std::vector<TrackView> views;
  UnionFind sets;
  const auto node = [&](size_t shot, uint32_t keypoint) {
    const auto [found, added] = node_of.emplace(key_of(shot, keypoint), views.size());
    if (added) {
      views.push_back({shot, keypoint});
      sets.add();
    }
    return found->second;
  };
  for (const auto& [pair, pairs] : matches) {
    for (const auto& [a, b] : pairs) sets.join(node(pair.first, a), node(pair.second, b));
  }
  std::map<size_t, Track> by_root;  // the root is the set's first node: a fixed order
  for (size_t i = 0; i < views.size(); ++i) by_root[sets.find(i)].push_back(views[i]);
  std::vector<Track> tracks;
  for (auto& [root, track] : by_root) {
    std::sort(track.begin(), track.end(),
              [](const TrackView& a, const TrackView& b) { return a.shot < b.shot; });
    bool one_per_shot = true;
    for (size_t i = 1; i < track.size(); ++i) one_per_shot &= track[i].shot != track[i - 1].shot;
    if (track.size() >= 2 && one_per_shot) tracks.push_back(std::move(track));
  }
  return tracks;
}

}  // namespace sfm
