// The configuration of `scanhost scan`: a TOML file (every key optional) overridden by the
// command line. Unknown keys and bad values are rejected with the key and the reason.
//
//   profile = "mechanics/profile/turntable.toml"   port = "auto"   baud = 115200
//   images = 80   start_deg = 0.0   direction = "ccw"   mode = "step"   reconstruct = true
//   [motion]  settle_ms = 0  spin_rpm = 1.0  home = false  move_timeout_ms = 30000
//             position_tolerance_deg = 0.2  boot_timeout_ms = 3000
//   [shots]   reshoots = 3  min_sharpness_ratio = 0.5  min_level = 20  max_level = 235
//             max_clipped = 0.25
//   [camera]  backend = "network"  address = "127.0.0.1:47800"  source = ""  folder = ""
//             gpio_chip = "gpiochip0"  gpio_line = 17  pulse_ms = 100  active_low = false
//             keep_on_card = false  timeout_ms = 15000  token = ""
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace config {

// A bad configuration: the message names the file or flag, the key and the reason.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct MotionConfig {
  int settle_ms = 0;                    // host wait after `@done`, on top of the firmware's settle
  double spin_rpm = 1.0;                // platter speed in continuous mode
  bool home = false;                    // HOME before the first shot
  int move_timeout_ms = 30000;          // from MOVE to its `@done`
  double position_tolerance_deg = 0.2;  // reported angle against commanded, else the move is redone
  int boot_timeout_ms = 3000;           // for the `@boot` banner after opening the port
};

struct ShotConfig {
  int reshoots = 3;                  // extra tries per shot after a failed capture or check
  double min_sharpness_ratio = 0.5;  // of the running median of accepted shots
  double min_level = 20;             // mean grey level range (0..255)
  double max_level = 235;
  double max_clipped = 0.25;  // fraction of pixels at 0..2 or 253..255
};

struct CameraConfig {
  std::string backend = "network";          // network, opencv, gphoto2, gpio, folder
  std::string address = "127.0.0.1:47800";  // network: host:port
  std::string source;                       // opencv: device, URL, video file or image sequence
  std::string folder;                       // folder: images to import; gpio: pickup folder
  std::string gpio_chip = "gpiochip0";
  int gpio_line = 17;
  int pulse_ms = 100;
  bool active_low = false;
  bool keep_on_card = false;  // gphoto2
  int timeout_ms = 15000;     // one capture
  std::string token;          // network: the camera's shared secret (also SCANHOST_CAMERA_TOKEN)
};

struct ScanConfig {
  std::filesystem::path profile;  // machine profile; empty: the built-in default
  std::string port = "auto";
  int baud = 115200;
  int images = 80;
  double start_deg = 0;
  int direction = +1;         // +1 counter-clockwise from above ("ccw"), -1 clockwise ("cw")
  std::string mode = "step";  // "step": move, stop, shoot; "continuous": spin, shoot on @pos
  bool reconstruct = true;
  MotionConfig motion;
  ShotConfig shots;
  CameraConfig camera;
};

// The environment variable that gives the network camera's token (over the config file's).
constexpr const char* kCameraTokenVariable = "SCANHOST_CAMERA_TOKEN";

// Reads a TOML file over the defaults in `config`. Throws ConfigError.
void load_scan_config(const std::filesystem::path& path, ScanConfig* config);
// Reads TOML text; `source` names it in errors. Throws ConfigError.
void parse_scan_config(const std::string& text, const std::string& source, ScanConfig* config);
// Checks every value's range (after the command line's overrides). Throws ConfigError.
void validate(const ScanConfig& config);
// "ccw" / "cw" to +1 / -1; throws ConfigError naming `key`.
int parse_direction(const std::string& text, const std::string& key);

}  // namespace config
