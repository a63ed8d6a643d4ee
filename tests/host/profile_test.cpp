#include "profile/machine_profile.h"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>

namespace {

std::filesystem::path write_profile(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("scanner_profile_" + name + ".toml");
  std::ofstream(path) << text;
  return path;
}

std::string load_error(const std::string& text) {
  try {
    profile::load_profile(write_profile("bad", text));
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(MachineProfile, ShippedProfileIsValidAndTurnsWholeSteps) {
  const profile::MachineProfile p = profile::load_profile(MACHINE_PROFILE_PATH);
  EXPECT_EQ(uint64_t{p.steps_per_platter_rev()} * p.gear_motor_teeth,
            uint64_t{p.steps_per_rev} * p.step_mode * p.gear_platter_teeth);
  EXPECT_LE(p.max_object_diameter_mm, p.platter_diameter_mm);
}

TEST(MachineProfile, ReadsEveryKindOfValue) {
  const auto p = profile::load_profile(write_profile("good", R"(
[motor]
type = "dc"
step_mode = "full"
invert_direction = true
max_speed = 1234
[gear]
motor_teeth = 12
platter_teeth = 60
[camera]
distance_mm = 333.5
)"));
  EXPECT_EQ(p.motor_type, profile::MotorType::kDc);
  EXPECT_EQ(p.step_mode, 1);
  EXPECT_TRUE(p.invert_direction);
  EXPECT_EQ(p.max_speed, 1234u);
  EXPECT_DOUBLE_EQ(p.camera_distance_mm, 333.5);
  EXPECT_EQ(p.steps_per_platter_rev(), 200u * 60 / 12);
}

TEST(MachineProfile, RejectsBadValuesNamingTheKey) {
  EXPECT_NE(load_error("[motor]\nmax_speed = 0\n").find("[motor] max_speed must be in"),
            std::string::npos);
  EXPECT_NE(load_error("[motor]\ntype = \"servo\"\n").find("must be one of \"stepper\", \"dc\""),
            std::string::npos);
  EXPECT_NE(load_error("[motor]\nhold_duty = 2.5\n").find("hold_duty must be an integer"),
            std::string::npos);
  EXPECT_NE(load_error("[gear]\nmotor_teeth = 7\n").find("whole number of steps"),
            std::string::npos);
  EXPECT_NE(load_error("[motor\n").find(":1:"), std::string::npos);
}

TEST(MachineProfile, CameraSectionGivesTheIntrinsicsAndAim) {
  const profile::MachineProfile shipped = profile::load_profile(MACHINE_PROFILE_PATH);
  EXPECT_EQ(shipped.camera_image_width, 1280u) << "the issue's default resolution";
  EXPECT_EQ(shipped.camera_image_height, 960u);
  EXPECT_DOUBLE_EQ(shipped.camera_cx(), 640) << "no cx_px: the image centre";
  EXPECT_DOUBLE_EQ(shipped.camera_cy(), 480);
  const auto p = profile::load_profile(write_profile("camera", R"(
[camera]
image_width = 800
image_height = 600
focal_px = 950.5
cx_px = 401.25
aim_height_mm = 55
)"));
  EXPECT_EQ(p.camera_image_width, 800u);
  EXPECT_EQ(p.camera_image_height, 600u);
  EXPECT_DOUBLE_EQ(p.camera_focal_px, 950.5);
  EXPECT_DOUBLE_EQ(p.camera_cx(), 401.25);
  EXPECT_DOUBLE_EQ(p.camera_cy(), 300);
  EXPECT_DOUBLE_EQ(p.camera_aim_height_mm, 55);
}

TEST(MachineProfile, RejectsBadCameraValuesNamingTheKey) {
  EXPECT_NE(load_error("[camera]\nimage_width = 10\n").find("[camera] image_width must be in"),
            std::string::npos);
  EXPECT_NE(load_error("[camera]\nfocal_px = 0\n").find("[camera] focal_px is out of range"),
            std::string::npos);
  EXPECT_NE(load_error("[camera]\nfocal_px = \"wide\"\n").find("focal_px must be a number"),
            std::string::npos);
  EXPECT_NE(load_error("[camera]\nimage_width = 640\ncx_px = 700\n")
                .find("[camera] cx_px must lie inside image_width"),
            std::string::npos);
  EXPECT_NE(load_error("[camera]\ncy_px = -1\n").find("[camera] cy_px is out of range"),
            std::string::npos);
}

TEST(MachineProfile, FirmwareHeaderCarriesTheProfilesNumbers) {
  const profile::MachineProfile p = profile::load_profile(MACHINE_PROFILE_PATH);
  const std::string header = profile::firmware_defaults_header(p, "turntable.toml");
  std::smatch m;
  ASSERT_TRUE(
      std::regex_search(header, m, std::regex(R"(#define MACHINE_GEAR_PLATTER_TEETH (\d+))")));
  EXPECT_EQ(std::stoul(m[1]), p.gear_platter_teeth);
  ASSERT_TRUE(std::regex_search(header, m, std::regex(R"(#define MACHINE_MAX_SPEED (\d+)UL)")));
  EXPECT_EQ(std::stoul(m[1]), p.max_speed);
  EXPECT_NE(header.find("#define MACHINE_STEP_MODE " + std::to_string(p.step_mode)),
            std::string::npos);
}

}  // namespace
