#include "sim_scan_checks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "scanfolder/scan_writer.h"
#include "sim/capture_truth.h"

namespace simscan {
namespace fs = std::filesystem;

std::vector<Shot> read_scan(const fs::path& dir) {
  std::vector<Shot> shots;
  std::ifstream in(dir / "journal.jsonl");
  for (std::string line; std::getline(in, line);) {
    const nlohmann::json record = nlohmann::json::parse(line);
    Shot shot;
    shot.index = record.at("index").get<int>();
    shot.file = record.at("file").get<std::string>();
    shot.commanded_deg = record.at("commanded_deg").get<double>();
    shot.sha256 = record.at("sha256").get<std::string>();
    const std::string stem = fs::path(shot.file).stem().string();
    shot.true_deg = scanfolder::read_capture_truth(dir / "groundtruth/cameras" / (stem + ".json"))
                        .at("platter_angle_deg")
                        .get<double>();
    shots.push_back(shot);
  }
  return shots;
}

double angle_error(const Shot& shot, double zero) {
  return std::fmod(shot.true_deg - zero - shot.commanded_deg + 540.0, 360.0) - 180.0;
}

namespace {

std::string file_sha256(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  const std::string data = bytes.str();
  return scanfolder::sha256_hex(data.data(), data.size());
}

}  // namespace

void expect_complete_scan(const fs::path& dir, int images, double tolerance_deg) {
  const std::vector<Shot> shots = read_scan(dir);
  ASSERT_EQ(shots.size(), static_cast<size_t>(images)) << dir;
  std::set<std::string> checksums, files;
  for (size_t i = 0; i < shots.size(); ++i) {
    const Shot& shot = shots[i];
    EXPECT_EQ(shot.index, static_cast<int>(i));
    EXPECT_NEAR(shot.commanded_deg, 360.0 * static_cast<double>(i) / images, 1e-9);
    EXPECT_EQ(file_sha256(dir / shot.file), shot.sha256) << shot.file;
    checksums.insert(shot.sha256);
    files.insert(shot.file);
    const double error = angle_error(shot, shots[0].true_deg);
    EXPECT_LT(std::abs(error), tolerance_deg) << "shot " << i << " commanded " << shot.commanded_deg
                                              << "°, true " << shot.true_deg << "°";
  }
  EXPECT_EQ(checksums.size(), shots.size()) << "two shots share an image";
  EXPECT_EQ(files.size(), shots.size());
  size_t on_disk = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(dir / "images")) {
    ++on_disk;
    EXPECT_EQ(files.count("images/" + e.path().filename().string()), 1u) << "stray " << e.path();
  }
  EXPECT_EQ(on_disk, shots.size());
}

}  // namespace simscan
