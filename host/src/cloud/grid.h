// A uniform grid of cubic cells over a cloud, for fixed-radius neighbour search: every point within
// one cell side of a query lies in the 3x3x3 block of cells around the query's cell. Written by
// hand because neither nanoflann nor PCL has one, and a radius query here touches 27 cells of
// contiguous, cache-friendly coordinates instead of walking a k-d tree (DBSCAN's and the outlier
// filters' hot loop). Points are kept sorted by cell, x-major, so the three cells of a block that
// differ only in z are one contiguous run: a block is at most 9 runs.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace cloud {

class CellGrid {
 public:
  // The runs of sorted point indices [first, second) that make up a cell's 3x3x3 block.
  struct Block {
    std::array<std::pair<uint32_t, uint32_t>, 9> runs;
    int count = 0;
  };

  // Sorts `points` into cells of side `cell`. Throws std::invalid_argument for a side that is not
  // positive, a point that is not finite, or a cloud more than 2^21 cells across on an axis.
  CellGrid(const std::vector<Eigen::Vector3f>& points, float cell);

  size_t size() const { return order_.size(); }
  size_t cells() const { return cell_keys_.size(); }
  float cell_size() const { return cell_; }
  // The input index of sorted point p.
  uint32_t original(uint32_t p) const { return order_[p]; }
  // Sorted point p's coordinates.
  Eigen::Vector3f point(uint32_t p) const { return {x_[p], y_[p], z_[p]}; }
  // Sorted points of cell c: [cell_begin(c), cell_begin(c + 1)).
  uint32_t cell_begin(size_t c) const { return cell_start_[c]; }
  // The 3x3x3 block around cell c.
  Block block(size_t c) const;
  // Distance from q to the nearest face of the block around its cell c: every point closer than
  // this to q is in the block.
  float block_margin(size_t c, const Eigen::Vector3f& q) const;

  // Calls f(p, squared distance) for the sorted points p of `block` closer than sqrt(r2) to q,
  // until f returns false. Returns false when f stopped it.
  template <class F>
  bool for_each_near(const Block& block, const Eigen::Vector3f& q, float r2, F&& f) const {
    for (int r = 0; r < block.count; ++r) {
      for (uint32_t p = block.runs[r].first; p != block.runs[r].second; ++p) {
        const float dx = x_[p] - q.x(), dy = y_[p] - q.y(), dz = z_[p] - q.z();
        const float d2 = dx * dx + dy * dy + dz * dz;
        if (d2 < r2 && !f(p, d2)) return false;
      }
    }
    return true;
  }

  // Appends to `out` the squared distances from q of the points of `block` closer than sqrt(r2);
  // branch-free, for the kNN's scan of whole blocks.
  void squared_distances_within(const Block& block, const Eigen::Vector3f& q, float r2,
                                std::vector<float>& out) const;

 private:
  float cell_;
  Eigen::Vector3f low_;
  std::vector<uint32_t> order_;       // sorted position -> input index
  std::vector<float> x_, y_, z_;      // coordinates in sorted order
  std::vector<uint64_t> cell_keys_;   // occupied cells, ascending
  std::vector<uint32_t> cell_start_;  // first sorted point of each cell, then size()
};

}  // namespace cloud
