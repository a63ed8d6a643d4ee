// Read-only access to the parts of a COLMAP database (SQLite) that the pipeline needs: which id
// COLMAP gave each image, its keypoints, and the verified matches of each image pair.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

struct sqlite3;

namespace colmap {

struct DatabaseImage {
  uint32_t id = 0;
  uint32_t camera_id = 0;
  std::string name;
};

// Two-view geometry of an image pair after geometric verification.
struct VerifiedPair {
  int inliers = 0;
  int config = 0;  // COLMAP's TwoViewGeometry::ConfigurationType
  // Pure rotation or a plane: no depth from this pair, a poor first pair for the mapper.
  bool degenerate() const { return config == 1 || config == 4 || config == 5 || config == 6; }
};

class ColmapDatabase {
 public:
  // Opens read-only; throws std::runtime_error when the file is missing or not a database.
  explicit ColmapDatabase(const std::filesystem::path& path);
  ~ColmapDatabase();
  ColmapDatabase(const ColmapDatabase&) = delete;
  ColmapDatabase& operator=(const ColmapDatabase&) = delete;

  std::vector<DatabaseImage> images() const;

  // Verified pairs with at least one inlier, keyed by (smaller image id, larger image id).
  std::map<std::pair<uint32_t, uint32_t>, VerifiedPair> verified_pairs() const;

  // The keypoints' positions in an image, pixels (COLMAP's: the top-left pixel's centre at 0.5,
  // 0.5); empty when it has none. Throws std::runtime_error for a malformed blob.
  std::vector<Eigen::Vector2d> keypoints(uint32_t image_id) const;

  // The inlier matches of every verified pair, keyed as verified_pairs(): (keypoint index in the
  // first image, in the second). Throws std::runtime_error for a malformed blob.
  std::map<std::pair<uint32_t, uint32_t>, std::vector<std::pair<uint32_t, uint32_t>>>
  inlier_matches() const;

 private:
  std::filesystem::path path_;
  sqlite3* db_ = nullptr;
};

}  // namespace colmap
