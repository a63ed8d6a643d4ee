#include "config/scan_config.h"

#include <gtest/gtest.h>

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

TEST(ScanConfig, MissingFileIsAnError) {
  config::ScanConfig c;
  EXPECT_THROW(config::load_scan_config("/nonexistent/scan.toml", &c), config::ConfigError);
}

}  // namespace
