#include "config/scan_config.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "app/scan_command.h"

namespace {

// The message of the ConfigError that parsing `text` raises, or "" when it parses.
std::string error_of(const std::string& text) {
  config::ScanConfig c;
  try {
    config::parse_scan_config(text, "scan.toml", &c);
    config::validate(c);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ScanConfig, ReadsEveryTable) {
  config::ScanConfig c;
  config::parse_scan_config(R"(
images = 36
direction = "cw"
mode = "continuous"
port = "/dev/ttyACM1"
[motion]
settle_ms = 400
spin_rpm = 2.5
[shots]
reshoots = 5
min_sharpness_ratio = 0.3
[camera]
backend = "opencv"
source = "/dev/video2"
)",
                            "scan.toml", &c);
  config::validate(c);
  EXPECT_EQ(c.images, 36);
  EXPECT_EQ(c.direction, -1);
  EXPECT_EQ(c.mode, "continuous");
  EXPECT_EQ(c.port, "/dev/ttyACM1");
  EXPECT_EQ(c.motion.settle_ms, 400);
  EXPECT_DOUBLE_EQ(c.motion.spin_rpm, 2.5);
  EXPECT_EQ(c.shots.reshoots, 5);
  EXPECT_DOUBLE_EQ(c.shots.min_sharpness_ratio, 0.3);
  EXPECT_EQ(c.camera.backend, "opencv");
  EXPECT_EQ(c.camera.source, "/dev/video2");
  EXPECT_EQ(c.baud, 115200) << "absent keys keep their defaults";
}

TEST(ScanConfig, UnknownKeysAreRejectedByName) {
  EXPECT_EQ(error_of("imagez = 3\n"), "scan.toml: imagez is not a known key");
  EXPECT_EQ(error_of("[shots]\nreshoot = 2\n"), "scan.toml: shots.reshoot is not a known key");
  EXPECT_EQ(error_of("[lens]\nf = 2\n"), "scan.toml: lens is not a known key");
}

TEST(ScanConfig, BadValuesAreRejectedWithTheReason) {
  EXPECT_EQ(error_of("images = \"many\"\n"), "scan.toml: images must be an integer");
  EXPECT_EQ(error_of("images = 2.5\n"), "scan.toml: images must be an integer");
  EXPECT_EQ(error_of("direction = \"up\"\n"),
            "scan.toml: direction must be \"ccw\" or \"cw\" (is \"up\")");
  EXPECT_EQ(error_of("motion = 3\n"), "scan.toml: motion must be a table ([motion])");
  EXPECT_NE(error_of("images = 0\n").find("images must be in 1..3600"), std::string::npos);
  EXPECT_NE(error_of("[shots]\nreshoots = 99\n").find("shots.reshoots must be in 0..20"),
            std::string::npos);
  EXPECT_NE(error_of("[camera]\nbackend = \"webcam\"\n").find("camera.backend must be"),
            std::string::npos);
  EXPECT_NE(error_of("[camera]\nbackend = \"opencv\"\n").find("camera.source is required"),
            std::string::npos);
  EXPECT_NE(error_of("images = [\n").find("scan.toml:"), std::string::npos)
      << "a syntax error names the file";
  EXPECT_EQ(error_of(""), "");
}

TEST(ScanConfig, CommandLineOverridesTheFileAndIsValidatedToo) {
  app::ScanRequest request;
  request.images = 12;
  request.direction = "cw";
  request.no_reconstruct = true;
  const config::ScanConfig c = app::resolve_config(request);
  EXPECT_EQ(c.images, 12);
  EXPECT_EQ(c.direction, -1);
  EXPECT_FALSE(c.reconstruct);

  request.reshoots = -1;
  try {
    app::resolve_config(request);
    FAIL() << "a bad flag value must be rejected";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("shots.reshoots"), std::string::npos) << e.what();
  }
}

// The network camera's token: the config file, over it the environment (ps cannot show it), over
// both the flag.
TEST(ScanConfig, TheCameraTokenComesFromTheFileTheEnvironmentOrTheFlag) {
  const std::filesystem::path file = std::filesystem::path(testing::TempDir()) / "token_scan.toml";
  std::ofstream(file) << "[camera]\ntoken = \"from-file\"\n";
  app::ScanRequest request;
  request.config_file = file.string();
  unsetenv(config::kCameraTokenVariable);
  EXPECT_EQ(app::resolve_config(request).camera.token, "from-file");
  setenv(config::kCameraTokenVariable, "from-environment", 1);
  EXPECT_EQ(app::resolve_config(request).camera.token, "from-environment");
  request.camera_token = "from-flag";
  EXPECT_EQ(app::resolve_config(request).camera.token, "from-flag");
  unsetenv(config::kCameraTokenVariable);
}

TEST(ScanConfig, IntegersBeyondAnIntAreRefusedNotCut) {
  EXPECT_NE(error_of("images = 4294967304\n").find("images is out of range (is 4294967304)"),
            std::string::npos);
  EXPECT_NE(error_of("[motion]\nsettle_ms = -9223372036854775808\n").find("out of range"),
            std::string::npos);
  EXPECT_NE(error_of("[camera]\ngpio_line = 4294967313\n").find("out of range"), std::string::npos);
}

TEST(ScanConfig, MissingFileIsAnError) {
  config::ScanConfig c;
  EXPECT_THROW(config::load_scan_config("/nonexistent/scan.toml", &c), config::ConfigError);
}

}  // namespace
