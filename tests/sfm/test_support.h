// Helpers of the sfm tests: a fresh temporary folder, the reference data, COLMAP's presence.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "util/process.h"

namespace sfm_test {

// A new empty folder under the system's temporary folder, removed by the destructor.
class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              (name + "-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
               "-" + std::to_string(reinterpret_cast<uintptr_t>(this)))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline std::filesystem::path middlebury(const std::string& set) {
  return std::filesystem::path(SCANNER_DATA_DIR) / "middlebury" / set;
}

// The Stanford bunny, the simulator's ground-truth object.
inline std::filesystem::path bunny_mesh() {
  return std::filesystem::path(SCANNER_PROJECT_DATA_DIR) / "meshes" / "bunny.ply";
}

inline bool have_colmap() {
  return util::find_program("colmap").has_value();
}

}  // namespace sfm_test

// Skips the test, naming what is missing, when COLMAP or a data set is absent.
#define SFM_REQUIRE_COLMAP()                                                             \
  do {                                                                                   \
    if (!sfm_test::have_colmap()) GTEST_SKIP() << "colmap not in PATH (Debian: colmap)"; \
  } while (0)
#define SFM_REQUIRE_DATA(dir)                                                                     \
  do {                                                                                            \
    if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "reference data missing: " << (dir); \
  } while (0)
