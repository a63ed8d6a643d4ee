#include "colmap/database.h"

#include <sqlite3.h>

#include <cstring>
#include <functional>
#include <stdexcept>

namespace colmap {
namespace {

// COLMAP packs an image pair into one integer (src/base/database.cc).
constexpr uint64_t kMaxImageId = 2147483647;

void for_each_row(sqlite3* db, const std::filesystem::path& path, const char* sql,
                  const std::function<void(sqlite3_stmt*)>& on_row) {
  sqlite3_stmt* statement = nullptr;
  if (sqlite3_prepare_v2(db, sql, -1, &statement, nullptr) != SQLITE_OK) {
    const std::string error = sqlite3_errmsg(db);
    sqlite3_finalize(statement);
    throw std::runtime_error(path.string() + ": not a COLMAP database (" + error + ")");
  }
  int rc;
  while ((rc = sqlite3_step(statement)) == SQLITE_ROW) on_row(statement);
  sqlite3_finalize(statement);
  if (rc != SQLITE_DONE) throw std::runtime_error(path.string() + ": " + sqlite3_errmsg(db));
}

// A blob of `rows` x `cols` values of `T`, row-major; throws when its size does not say so.
template <typename T>
std::vector<T> blob_of(sqlite3_stmt* row, int column, int64_t rows, int64_t cols,
                       const std::filesystem::path& path) {
  const void* data = sqlite3_column_blob(row, column);
  const int64_t bytes = sqlite3_column_bytes(row, column);
  if (rows < 0 || cols < 0 || bytes != rows * cols * static_cast<int64_t>(sizeof(T))) {
    throw std::runtime_error(path.string() + ": a blob of " + std::to_string(bytes) +
                             " bytes is not " + std::to_string(rows) + "x" + std::to_string(cols) +
                             " values");
  }
  std::vector<T> values(static_cast<size_t>(rows * cols));
  if (bytes > 0) std::memcpy(values.data(), data, static_cast<size_t>(bytes));
  return values;
}

std::pair<uint32_t, uint32_t> pair_of(uint64_t pair_id) {
  return {static_cast<uint32_t>(pair_id / kMaxImageId),
          static_cast<uint32_t>(pair_id % kMaxImageId)};
}

}  // namespace

ColmapDatabase::ColmapDatabase(const std::filesystem::path& path) : path_(path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw std::runtime_error(path.string() + ": COLMAP database missing");
  }
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    const std::string error = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw std::runtime_error(path.string() + ": cannot open (" + error + ")");
  }
}

ColmapDatabase::~ColmapDatabase() {
  sqlite3_close(db_);
}

std::vector<DatabaseImage> ColmapDatabase::images() const {
  std::vector<DatabaseImage> images;
  for_each_row(db_, path_, "SELECT image_id, camera_id, name FROM images ORDER BY image_id",
               [&images](sqlite3_stmt* row) {
                 const unsigned char* name = sqlite3_column_text(row, 2);
                 images.push_back({static_cast<uint32_t>(sqlite3_column_int64(row, 0)),
                                   static_cast<uint32_t>(sqlite3_column_int64(row, 1)),
                                   name ? reinterpret_cast<const char*>(name) : ""});
               });
  return images;
}

std::map<std::pair<uint32_t, uint32_t>, VerifiedPair> ColmapDatabase::verified_pairs() const {
  std::map<std::pair<uint32_t, uint32_t>, VerifiedPair> pairs;
  for_each_row(db_, path_, "SELECT pair_id, rows, config FROM two_view_geometries WHERE rows > 0",
               [&pairs](sqlite3_stmt* row) {
                 const auto pair_id = static_cast<uint64_t>(sqlite3_column_int64(row, 0));
                 pairs[pair_of(pair_id)] = {sqlite3_column_int(row, 1), sqlite3_column_int(row, 2)};
               });
  return pairs;
}

std::vector<Eigen::Vector2d> ColmapDatabase::keypoints(uint32_t image_id) const {
  std::vector<Eigen::Vector2d> points;
  const std::string sql =
      "SELECT rows, cols, data FROM keypoints WHERE image_id = " + std::to_string(image_id);
  for_each_row(db_, path_, sql.c_str(), [&](sqlite3_stmt* row) {
    const int64_t rows = sqlite3_column_int64(row, 0), cols = sqlite3_column_int64(row, 1);
    if (rows > 0 && cols < 2) throw std::runtime_error(path_.string() + ": keypoints without x, y");
    const std::vector<float> values = blob_of<float>(row, 2, rows, cols, path_);
    for (int64_t r = 0; r < rows; ++r) {
      points.emplace_back(values[static_cast<size_t>(r * cols)],
                          values[static_cast<size_t>(r * cols + 1)]);
    }
  });
  return points;
}

std::map<std::pair<uint32_t, uint32_t>, std::vector<std::pair<uint32_t, uint32_t>>>
ColmapDatabase::inlier_matches() const {
  std::map<std::pair<uint32_t, uint32_t>, std::vector<std::pair<uint32_t, uint32_t>>> matches;
  for_each_row(
      db_, path_, "SELECT pair_id, rows, cols, data FROM two_view_geometries WHERE rows > 0",
      [&](sqlite3_stmt* row) {
        const int64_t rows = sqlite3_column_int64(row, 1), cols = sqlite3_column_int64(row, 2);
        if (cols != 2) throw std::runtime_error(path_.string() + ": matches not in pairs");
        const std::vector<uint32_t> values = blob_of<uint32_t>(row, 3, rows, cols, path_);
        auto& pair = matches[pair_of(static_cast<uint64_t>(sqlite3_column_int64(row, 0)))];
        for (size_t r = 0; r + 1 < values.size(); r += 2)
          pair.emplace_back(values[r], values[r + 1]);
      });
  return matches;
}

}  // namespace colmap
