#include "colmap/database.h"

#include <sqlite3.h>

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
                 const uint64_t pair_id = static_cast<uint64_t>(sqlite3_column_int64(row, 0));
                 const auto second = static_cast<uint32_t>(pair_id % kMaxImageId);
                 const auto first = static_cast<uint32_t>(pair_id / kMaxImageId);
                 pairs[{first, second}] = {sqlite3_column_int(row, 1), sqlite3_column_int(row, 2)};
               });
  return pairs;
}

}  // namespace colmap
