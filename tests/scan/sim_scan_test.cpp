// `scanhost scan --sim`: the built-in simulator reached through the real serial (termios pty) and
// network camera code. Each shot's true platter angle (the simulator's ground truth) must match
// its commanded angle; the scan's zero is where the platter stood at the first shot, since the
// gear's backlash is taken up before it.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/scan_command.h"
#include "sim/ground_truth.h"

namespace {
namespace fs = std::filesystem;

std::vector<nlohmann::json> journal(const fs::path& dir) {
  std::vector<nlohmann::json> records;
  std::ifstream in(dir / "journal.jsonl");
  for (std::string line; std::getline(in, line);) records.push_back(nlohmann::json::parse(line));
  return records;
}

TEST(SimScan, EveryShotAtItsCommandedAngleWithGroundTruth) {
  const fs::path dir = fs::path(testing::TempDir()) / "scan_sim_shots";
  fs::remove_all(dir);
  app::ScanRequest r;
  r.out = dir.string();
  r.images = 6;
  r.sim = true;
  r.sim_speed = 4;
  r.sim_object = "vase";
  r.sim_width = 320;
  r.sim_height = 240;
  r.no_reconstruct = true;
  std::ostringstream out, err;
  ASSERT_EQ(app::run_scan(r, {}, out, err), 0) << err.str();
  EXPECT_NE(out.str().find("scan complete: 6/6 shots"), std::string::npos) << out.str();

  const std::vector<nlohmann::json> shots = journal(dir);
  ASSERT_EQ(shots.size(), 6u);
  double zero = 0;
  for (size_t i = 0; i < shots.size(); ++i) {
    char stem[8];
    std::snprintf(stem, sizeof stem, "%04zu", i);
    const nlohmann::json truth = sim::read_ground_truth(dir / "groundtruth/cameras" / (std::string(stem) + ".json"));
    const double true_deg = truth.at("platter_angle_deg").get<double>();
    if (i == 0) zero = true_deg;
    const double commanded = shots[i].at("commanded_deg").get<double>();
    EXPECT_NEAR(commanded, 60.0 * static_cast<double>(i), 1e-9);
    double error = std::fmod(true_deg - zero - commanded + 540.0, 360.0) - 180.0;
    EXPECT_LT(std::abs(error), 0.05) << "shot " << i << ": true " << true_deg << "°";
    EXPECT_TRUE(fs::is_regular_file(dir / "groundtruth/masks" / (std::string(stem) + ".png")));
    EXPECT_TRUE(fs::is_regular_file(dir / shots[i].at("file").get<std::string>()));
  }
  EXPECT_GT(fs::file_size(dir / "groundtruth/object.ply"), 1000u);
}

}  // namespace
