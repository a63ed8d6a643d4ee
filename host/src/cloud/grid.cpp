#include "cloud/grid.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace cloud {
namespace {

constexpr int kBits = 21;
constexpr int64_t kMaxCell = (int64_t(1) << kBits) - 2;  // room for the +1 neighbour

uint64_t key_of(int64_t x, int64_t y, int64_t z) {
  return (uint64_t(x) << (2 * kBits)) | (uint64_t(y) << kBits) | uint64_t(z);
}

int64_t axis(uint64_t key, int a) {
  return int64_t((key >> ((2 - a) * kBits)) & ((uint64_t(1) << kBits) - 1));
}

}  // namespace

CellGrid::CellGrid(const std::vector<Eigen::Vector3f>& points, float cell) {
  if (!(cell > 0) || !std::isfinite(cell)) {
    throw std::invalid_argument("cell grid: the cell side must be positive");
  }
  // A hair wider than asked, so that rounding never puts a point nearer than `cell` two cells off.
  cell_ = cell * (1 + 1e-5f);
  low_ = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  for (const Eigen::Vector3f& p : points) {
    if (!p.allFinite()) throw std::invalid_argument("cell grid: a point is not finite");
    low_ = low_.cwiseMin(p);
  }
  const size_t n = points.size();
  std::vector<std::pair<uint64_t, uint32_t>> keyed(n);
  tbb::parallel_for(size_t(0), n, [&](size_t i) {
    int64_t c[3];
    for (int a = 0; a < 3; ++a) {
      c[a] = int64_t(std::floor((double(points[i][a]) - double(low_[a])) / double(cell_)));
      if (c[a] > kMaxCell) {
        throw std::invalid_argument("cell grid: the cloud spans more than 2^21 cells on an axis");
      }
    }
    keyed[i] = {key_of(c[0], c[1], c[2]), uint32_t(i)};
  });
  tbb::parallel_sort(keyed.begin(), keyed.end());
  order_.resize(n);
  x_.resize(n);
  y_.resize(n);
  z_.resize(n);
  for (size_t p = 0; p < n; ++p) {
    const uint32_t i = keyed[p].second;
    order_[p] = i;
    x_[p] = points[i].x();
    y_[p] = points[i].y();
    z_[p] = points[i].z();
    if (p == 0 || keyed[p].first != keyed[p - 1].first) {
      cell_keys_.push_back(keyed[p].first);
      cell_start_.push_back(uint32_t(p));
    }
  }
  cell_start_.push_back(uint32_t(n));
}

CellGrid::Block CellGrid::block(size_t c) const {
  const uint64_t key = cell_keys_[c];
  const int64_t cx = axis(key, 0), cy = axis(key, 1), cz = axis(key, 2);
  Block block;
  for (int64_t x = cx - 1; x <= cx + 1; ++x) {
    for (int64_t y = cy - 1; y <= cy + 1; ++y) {
      if (x < 0 || y < 0) continue;
      const auto first = std::lower_bound(cell_keys_.begin(), cell_keys_.end(),
                                          key_of(x, y, std::max<int64_t>(cz - 1, 0)));
      const auto last = std::upper_bound(first, cell_keys_.end(), key_of(x, y, cz + 1));
      if (first == last) continue;
      block.runs[block.count++] = {cell_start_[size_t(first - cell_keys_.begin())],
                                   cell_start_[size_t(last - cell_keys_.begin())]};
    }
  }
  return block;
}

float CellGrid::block_margin(size_t c, const Eigen::Vector3f& q) const {
  float margin = std::numeric_limits<float>::max();
  for (int a = 0; a < 3; ++a) {
    const float from = low_[a] + float(axis(cell_keys_[c], a) - 1) * cell_;
    margin = std::min({margin, q[a] - from, from + 3 * cell_ - q[a]});
  }
  // The widening in the constructor covers the rounding of the cell's faces.
  return std::max(0.0f, margin - 1e-5f * cell_);
}

void CellGrid::squared_distances_within(const Block& block, const Eigen::Vector3f& q, float r2,
                                        std::vector<float>& out) const {
  size_t total = out.size();
  for (int r = 0; r < block.count; ++r) total += block.runs[r].second - block.runs[r].first;
  size_t n = out.size();
  out.resize(total);
  float* dst = out.data();
  const float *xs = x_.data(), *ys = y_.data(), *zs = z_.data();
  const float qx = q.x(), qy = q.y(), qz = q.z();
  for (int r = 0; r < block.count; ++r) {
    for (uint32_t p = block.runs[r].first; p != block.runs[r].second; ++p) {
      const float dx = xs[p] - qx, dy = ys[p] - qy, dz = zs[p] - qz;
      const float d2 = dx * dx + dy * dy + dz * dz;
      dst[n] = d2;
      n += d2 < r2;
    }
  }
  out.resize(n);
}

}  // namespace cloud
