// Read-only access to the parts of a COLMAP database (SQLite) that the pipeline needs: which id
// COLMAP gave each image, and how many verified matches each image pair has.
#pragma once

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

 private:
  std::filesystem::path path_;
  sqlite3* db_ = nullptr;
};

}  // namespace colmap
