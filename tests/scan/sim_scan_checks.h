// Reading back a `scan --sim` folder for the tests: each shot's journal record joined with the
// simulator's ground truth, and the checks every simulated scan must pass.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace simscan {

struct Shot {
  int index = 0;
  std::string file;
  double commanded_deg = 0;
  double true_deg = 0;  // the platter's true angle at the exposure (groundtruth/cameras)
  std::string sha256;   // as journalled
};

// The journal's shots in order, each with its ground truth; throws when a file is missing.
std::vector<Shot> read_scan(const std::filesystem::path& dir);
// True minus commanded angle, relative to `zero` (the true angle of shot 0), wrapped to ±180°.
double angle_error(const Shot& shot, double zero);
// Adds a gtest failure for every broken promise of a finished scan of `images` shots: indexes
// 0..images-1 in order, commanded at 360°/images apart, each image on disk with its journalled
// SHA-256, no two alike, no stray files, and every true angle within `tolerance_deg`.
void expect_complete_scan(const std::filesystem::path& dir, int images, double tolerance_deg);

}  // namespace simscan
