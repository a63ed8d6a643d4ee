// DBSCAN, statistical and radius outlier removal against brute-force references; automatic eps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "cloud/clean.h"
#include "cloud/dbscan.h"
#include "cloud/grid.h"
#include "cloud/outliers.h"
#include "cloud/voxel.h"

namespace cloud {
namespace {

using Points = std::vector<Eigen::Vector3f>;

// Gaussian blobs of `per_blob` points plus uniform noise in the unit cube.
Points blobs(int count, int per_blob, int noise, float sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(0, 1);
  std::normal_distribution<float> gauss(0, sigma);
  Points points;
  for (int b = 0; b < count; ++b) {
    const Eigen::Vector3f centre(0.2f + 0.6f * unit(rng), 0.2f + 0.6f * unit(rng),
                                 0.2f + 0.6f * unit(rng));
    for (int i = 0; i < per_blob * (b + 1); ++i) {
      points.push_back(centre + Eigen::Vector3f(gauss(rng), gauss(rng), gauss(rng)));
    }
  }
  for (int i = 0; i < noise; ++i) points.emplace_back(unit(rng), unit(rng), unit(rng));
  return points;
}

// Textbook O(n^2) DBSCAN with the same conventions: strict eps, border to nearest core.
std::vector<int32_t> brute_dbscan(const Points& p, float eps, size_t min_points) {
  const size_t n = p.size();
  auto near = [&](size_t i, size_t j) { return (p[i] - p[j]).squaredNorm() < eps * eps; };
  std::vector<uint8_t> core(n);
  for (size_t i = 0; i < n; ++i) {
    size_t c = 0;
    for (size_t j = 0; j < n; ++j) c += near(i, j);
    core[i] = c >= min_points;
  }
  std::vector<int32_t> label(n, -1);
  int32_t next = 0;
  for (size_t s = 0; s < n; ++s) {
    if (!core[s] || label[s] >= 0) continue;
    std::vector<size_t> stack{s};
    label[s] = next;
    while (!stack.empty()) {
      const size_t i = stack.back();
      stack.pop_back();
      for (size_t j = 0; j < n; ++j) {
        if (core[j] && label[j] < 0 && near(i, j)) {
          label[j] = next;
          stack.push_back(j);
        }
      }
    }
    ++next;
  }
  std::vector<int32_t> out = label;
  for (size_t i = 0; i < n; ++i) {
    if (core[i]) continue;
    float best = INFINITY;
    for (size_t j = 0; j < n; ++j) {
      const float d = (p[i] - p[j]).squaredNorm();
      if (core[j] && near(i, j) && d < best) {
        best = d;
        out[i] = label[j];
      }
    }
  }
  // Largest first, ties by the lowest member index.
  std::vector<size_t> size(next, 0), first(next, n);
  for (size_t i = 0; i < n; ++i) {
    if (out[i] < 0) continue;
    ++size[out[i]];
    first[out[i]] = std::min(first[out[i]], i);
  }
  std::vector<int32_t> order(next);
  for (int32_t l = 0; l < next; ++l) order[l] = l;
  std::sort(order.begin(), order.end(), [&](int32_t a, int32_t b) {
    return size[a] != size[b] ? size[a] > size[b] : first[a] < first[b];
  });
  std::vector<int32_t> rank(next);
  for (int32_t r = 0; r < next; ++r) rank[order[r]] = r;
  for (int32_t& l : out) {
    if (l >= 0) l = rank[l];
  }
  return out;
}

TEST(Dbscan, SameLabelsAsBruteForce) {
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const Points points = blobs(4, 60, 200, 0.02f, seed);
    for (float eps : {0.01f, 0.03f, 0.08f}) {
      DbscanOptions options;
      options.eps = eps;
      options.min_points = 6;
      const DbscanResult result = dbscan(points, options);
      const std::vector<int32_t> expected = brute_dbscan(points, eps, 6);
      EXPECT_EQ(result.labels, expected) << "seed " << seed << " eps " << eps;
      EXPECT_EQ(result.clusters, size_t(*std::max_element(expected.begin(), expected.end()) + 1));
    }
  }
}

TEST(Dbscan, AutomaticEpsSeparatesClustersFromNoise) {
  // Four blobs far apart in the unit cube, sparse noise: the knee lies between the blobs'
  // spacing and the noise's, so DBSCAN with it finds the four blobs and calls the noise noise.
  Points points;
  const Eigen::Vector3f centres[4] = {
      {0.2f, 0.2f, 0.2f}, {0.8f, 0.2f, 0.2f}, {0.2f, 0.8f, 0.8f}, {0.8f, 0.8f, 0.2f}};
  std::mt19937 rng(7);
  std::normal_distribution<float> gauss(0, 0.03f);
  std::uniform_real_distribution<float> unit(0, 1);
  for (int b = 0; b < 4; ++b) {
    for (int i = 0; i < 2000; ++i) {
      points.push_back(centres[b] + Eigen::Vector3f(gauss(rng), gauss(rng), gauss(rng)));
    }
  }
  for (int i = 0; i < 200; ++i) points.emplace_back(unit(rng), unit(rng), unit(rng));
  const float eps = auto_eps(points, 10);
  EXPECT_GT(eps, 0.005f);
  EXPECT_LT(eps, 0.1f);
  DbscanOptions options;
  options.min_points = 10;
  const DbscanResult result = dbscan(points, options);
  EXPECT_FLOAT_EQ(result.eps, eps);
  EXPECT_EQ(result.clusters, 4u);
  size_t noise_kept = 0, blob_dropped = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    if (i < 8000)
      blob_dropped += result.labels[i] < 0;
    else
      noise_kept += result.labels[i] >= 0;
  }
  EXPECT_LT(blob_dropped, 8000u / 50);  // < 2 % of the object lost
  EXPECT_LT(noise_kept, 200u / 4);      // most noise points are noise
}

TEST(Dbscan, VoxelPathKeepsTheClustersOfTheExactOne) {
  const Points points = blobs(3, 1200, 300, 0.02f, 11);
  DbscanOptions exact;
  exact.eps = 0.03f;
  exact.min_points = 10;
  DbscanOptions coarse = exact;
  coarse.max_points = 1000;  // force voxels
  const DbscanResult a = dbscan(points, exact), b = dbscan(points, coarse);
  ASSERT_TRUE(b.downsampled);
  EXPECT_LT(b.clustered_points, points.size() / 2);
  EXPECT_EQ(a.clusters, b.clusters);
  size_t agree = 0, in_a = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    in_a += a.labels[i] == 0;
    agree += a.labels[i] == 0 && b.labels[i] == 0;
  }
  EXPECT_GT(double(agree), 0.97 * double(in_a));
}

TEST(Dbscan, BadInputsThrowClearly) {
  const Points same(50, Eigen::Vector3f(1, 2, 3));
  EXPECT_THROW(auto_eps(same, 10), std::invalid_argument);
  EXPECT_THROW(auto_eps(Points(5, Eigen::Vector3f::Zero()), 10), std::invalid_argument);
  DbscanOptions zero;
  zero.min_points = 0;
  EXPECT_THROW(dbscan(same, zero), std::invalid_argument);
  DbscanOptions fixed;
  fixed.eps = 0.1f;
  EXPECT_TRUE(dbscan(Points{}, fixed).labels.empty());
}

TEST(CellGrid, BlocksHoldEveryPointWithinOneCellAndTheMarginIsSafe) {
  const Points points = blobs(3, 150, 300, 0.05f, 9);
  const float side = 0.07f;
  const CellGrid grid(points, side);
  ASSERT_EQ(grid.size(), points.size());
  std::vector<uint8_t> seen(points.size(), 0);
  for (size_t c = 0; c < grid.cells(); ++c) {
    const CellGrid::Block block = grid.block(c);
    for (uint32_t p = grid.cell_begin(c); p != grid.cell_begin(c + 1); ++p) {
      const Eigen::Vector3f q = grid.point(p);
      EXPECT_EQ(q, points[grid.original(p)]);
      seen[grid.original(p)] = 1;
      std::vector<uint32_t> in_block;
      grid.for_each_near(block, q, 1e9f, [&](uint32_t j, float) {
        in_block.push_back(grid.original(j));
        return true;
      });
      std::sort(in_block.begin(), in_block.end());
      const float margin = grid.block_margin(c, q);
      EXPECT_GE(margin, side * 0.99f);
      for (uint32_t i = 0; i < points.size(); ++i) {
        const float d = (points[i] - q).norm();
        if (d < std::max(side, margin)) {
          EXPECT_TRUE(std::binary_search(in_block.begin(), in_block.end(), i)) << p << " " << i;
        }
      }
    }
  }
  EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), long(points.size()));
  Points bad = points;
  bad[3].y() = NAN;
  EXPECT_THROW(CellGrid(bad, side), std::invalid_argument);
  EXPECT_THROW(CellGrid(points, 0), std::invalid_argument);
  DbscanOptions options;
  options.eps = 0.05f;
  EXPECT_THROW(dbscan(bad, options), std::invalid_argument);
  EXPECT_THROW(statistical_outliers(bad, 10, 2), std::invalid_argument);
  EXPECT_THROW(radius_outliers(bad, 0.05f, 3), std::invalid_argument);
}

// PCL's definition, written out naively: mean distance to the k nearest others.
std::vector<uint8_t> brute_sor(const Points& p, size_t k, double ratio) {
  std::vector<double> mean(p.size());
  for (size_t i = 0; i < p.size(); ++i) {
    std::vector<double> d;
    for (size_t j = 0; j < p.size(); ++j) d.push_back((p[i] - p[j]).norm());
    std::sort(d.begin(), d.end());
    double s = 0;
    for (size_t j = 1; j <= k; ++j) s += d[j];
    mean[i] = s / double(k);
  }
  double m = 0;
  for (double v : mean) m += v;
  m /= double(p.size());
  double var = 0;
  for (double v : mean) var += (v - m) * (v - m);
  const double threshold = m + ratio * std::sqrt(var / double(p.size() - 1));
  std::vector<uint8_t> keep(p.size());
  for (size_t i = 0; i < p.size(); ++i) keep[i] = mean[i] <= threshold;
  return keep;
}

TEST(Sor, SameKeptPointsAsBruteForce) {
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const Points points = blobs(2, 200, 100, 0.03f, seed);
    for (double ratio : {0.5, 1.0, 2.0}) {
      const auto keep = statistical_outliers(points, 12, ratio);
      const auto expected = brute_sor(points, 12, ratio);
      size_t differ = 0, dropped = 0;
      for (size_t i = 0; i < keep.size(); ++i) {
        differ += keep[i] != expected[i];
        dropped += !expected[i];
      }
      EXPECT_EQ(differ, 0u) << "seed " << seed << " ratio " << ratio;
      EXPECT_GT(dropped, 0u);
    }
  }
  EXPECT_THROW(statistical_outliers(Points(5), 10, 2), std::invalid_argument);
}

TEST(RadiusOutliers, SameKeptPointsAsBruteForce) {
  const Points points = blobs(2, 200, 200, 0.03f, 5);
  const auto keep = radius_outliers(points, 0.05f, 4);
  size_t kept = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    size_t others = 0;
    for (size_t j = 0; j < points.size(); ++j) {
      others += j != i && (points[i] - points[j]).squaredNorm() < 0.05f * 0.05f;
    }
    EXPECT_EQ(keep[i], others >= 4) << i;
    kept += keep[i];
  }
  EXPECT_GT(kept, 0u);
  EXPECT_LT(kept, points.size());
  EXPECT_THROW(radius_outliers(points, 0, 4), std::invalid_argument);
}

TEST(Voxelize, CentroidsCountsAndMap) {
  const Points points = {{0.1f, 0.1f, 0.1f}, {0.3f, 0.3f, 0.3f}, {1.5f, 0.2f, 0.2f}};
  const VoxelGrid grid = voxelize(points, 1.0f);
  ASSERT_EQ(grid.centroids.size(), 2u);
  EXPECT_EQ(grid.voxel_of[0], grid.voxel_of[1]);
  EXPECT_NE(grid.voxel_of[0], grid.voxel_of[2]);
  EXPECT_EQ(grid.counts[grid.voxel_of[0]], 2u);
  EXPECT_TRUE(grid.centroids[grid.voxel_of[0]].isApprox(Eigen::Vector3f(0.2f, 0.2f, 0.2f)));
  EXPECT_THROW(voxelize(points, 0), std::invalid_argument);
}

TEST(Clean, KeepsTheLargestBlobAndReportsEachStep) {
  PointCloud cloud;
  cloud.points = blobs(2, 1500, 300, 0.02f, 3);
  CleanOptions options;
  options.radius = 0.05f;
  CleanReport report;
  const PointCloud cleaned = clean(cloud, options, &report);
  ASSERT_EQ(report.steps.size(), 3u);
  EXPECT_EQ(report.steps[0].before, cloud.size());
  EXPECT_EQ(report.steps[2].after, cleaned.size());
  // The second blob (3000 points) is the largest; the first (1500) and the noise go.
  EXPECT_GT(cleaned.size(), 2500u);
  EXPECT_LT(cleaned.size(), 3000u);
  EXPECT_THROW(clean(PointCloud{}, options, nullptr), std::runtime_error);
  PointCloud degenerate;
  degenerate.points.assign(100, Eigen::Vector3f(1, 1, 1));
  EXPECT_THROW(clean(degenerate, options, nullptr), std::runtime_error);
}

}  // namespace
}  // namespace cloud
