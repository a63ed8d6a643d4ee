#include "config/scan_config.h"

#include <toml++/toml.h>

#include "util/printable.h"
#include "util/text_file.h"

#include <functional>
#include <limits>
#include <map>
#include <sstream>

namespace config {
namespace {

using Setter = std::function<void(const toml::node&, const std::string& key)>;
using Section = std::map<std::string, Setter>;

constexpr size_t kMaxConfigBytes = 1u << 20;  // a settings file is a few hundred bytes

[[noreturn]] void fail(const std::string& key, const std::string& why) {
  throw ConfigError(util::printable(key, 80) + " " + why);  // a quoted TOML key may hold anything
}

// Every integer key is an int: a value beyond it is refused here, in 64 bits, before it could be
// cut to a small one (4294967304 images would be 8).
Setter integer(int* out) {
  return [out](const toml::node& node, const std::string& key) {
    if (!node.is_integer()) fail(key, "must be an integer");
    const int64_t value = *node.value_exact<int64_t>();
    if (value < std::numeric_limits<int>::min() || value > std::numeric_limits<int>::max()) {
      fail(key, "is out of range (is " + std::to_string(value) + ")");
    }
    *out = static_cast<int>(value);
  };
}

Setter real(double* out) {
  return [out](const toml::node& node, const std::string& key) {
    if (!node.is_number()) fail(key, "must be a number");
    *out = *node.value<double>();
  };
}

Setter boolean(bool* out) {
  return [out](const toml::node& node, const std::string& key) {
    if (!node.is_boolean()) fail(key, "must be true or false");
    *out = *node.value<bool>();
  };
}

Setter text(std::string* out) {
  return [out](const toml::node& node, const std::string& key) {
    if (!node.is_string()) fail(key, "must be a string");
    *out = *node.value<std::string>();
  };
}

// Applies every key of `table` through `section`; a key it does not know is an error.
void apply(const toml::table& table, const Section& section, const std::string& prefix) {
  for (const auto& [name, node] : table) {
    const std::string key = prefix + std::string(name.str());
    const auto setter = section.find(std::string(name.str()));
    if (setter == section.end()) fail(key, "is not a known key");
    setter->second(node, key);
  }
}

void apply_root(const toml::table& root, ScanConfig* c) {
  std::string direction;
  std::string profile;
  const Section top = {
      {"profile", text(&profile)},        {"port", text(&c->port)},
      {"baud", integer(&c->baud)},        {"images", integer(&c->images)},
      {"start_deg", real(&c->start_deg)}, {"direction", text(&direction)},
      {"mode", text(&c->mode)},           {"reconstruct", boolean(&c->reconstruct)},
  };
  const Section motion = {
      {"settle_ms", integer(&c->motion.settle_ms)},
      {"spin_rpm", real(&c->motion.spin_rpm)},
      {"home", boolean(&c->motion.home)},
      {"move_timeout_ms", integer(&c->motion.move_timeout_ms)},
      {"position_tolerance_deg", real(&c->motion.position_tolerance_deg)},
      {"boot_timeout_ms", integer(&c->motion.boot_timeout_ms)},
  };
  const Section shots = {
      {"reshoots", integer(&c->shots.reshoots)},
      {"min_sharpness_ratio", real(&c->shots.min_sharpness_ratio)},
      {"min_level", real(&c->shots.min_level)},
      {"max_level", real(&c->shots.max_level)},
      {"max_clipped", real(&c->shots.max_clipped)},
  };
  const Section camera = {
      {"backend", text(&c->camera.backend)},
      {"address", text(&c->camera.address)},
      {"source", text(&c->camera.source)},
      {"folder", text(&c->camera.folder)},
      {"gpio_chip", text(&c->camera.gpio_chip)},
      {"gpio_line", integer(&c->camera.gpio_line)},
      {"pulse_ms", integer(&c->camera.pulse_ms)},
      {"active_low", boolean(&c->camera.active_low)},
      {"keep_on_card", boolean(&c->camera.keep_on_card)},
      {"timeout_ms", integer(&c->camera.timeout_ms)},
      {"token", text(&c->camera.token)},
  };
  const std::map<std::string, const Section*> tables = {
      {"motion", &motion}, {"shots", &shots}, {"camera", &camera}};
  for (const auto& [name, node] : root) {
    const std::string key(name.str());
    const auto table = tables.find(key);
    if (table == tables.end()) {
      const auto setter = top.find(key);
      if (setter == top.end()) fail(key, "is not a known key");
      setter->second(node, key);
      continue;
    }
    if (!node.is_table()) fail(key, "must be a table ([" + key + "])");
    apply(*node.as_table(), *table->second, key + ".");
  }
  if (!direction.empty()) c->direction = parse_direction(direction, "direction");
  if (!profile.empty()) c->profile = profile;
}

void range(double value, double min, double max, const std::string& key) {
  if (!(value >= min && value <= max)) {
    std::ostringstream why;
    why << "must be in " << min << ".." << max << " (is " << value << ")";
    fail(key, why.str());
  }
}

}  // namespace

int parse_direction(const std::string& text, const std::string& key) {
  if (text == "ccw") return +1;
  if (text == "cw") return -1;
  fail(key, "must be \"ccw\" or \"cw\" (is \"" + util::printable(text, 40) + "\")");
}

void parse_scan_config(const std::string& text, const std::string& source, ScanConfig* config) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream message;
    message << source << ":" << e.source().begin.line << ": " << util::printable(e.description());
    throw ConfigError(message.str());
  }
  try {
    apply_root(root, config);
  } catch (const ConfigError& e) {
    throw ConfigError(source + ": " + e.what());
  }
}

void load_scan_config(const std::filesystem::path& path, ScanConfig* config) {
  std::string text;
  try {
    text = util::read_text(path, kMaxConfigBytes);
  } catch (const std::runtime_error& e) {
    throw ConfigError(e.what());
  }
  parse_scan_config(text, path.string(), config);
}

void validate(const ScanConfig& c) {
  range(c.images, 1, 3600, "images");
  range(c.baud, 1200, 2000000, "baud");
  range(c.start_deg, -360, 360, "start_deg");
  if (c.mode != "step" && c.mode != "continuous") {
    fail("mode", "must be \"step\" or \"continuous\" (is \"" + util::printable(c.mode, 40) + "\")");
  }
  if (c.port.empty()) fail("port", "must name a serial port or be \"auto\"");
  range(c.motion.settle_ms, 0, 60000, "motion.settle_ms");
  range(c.motion.spin_rpm, 0.01, 60, "motion.spin_rpm");
  range(c.motion.move_timeout_ms, 100, 600000, "motion.move_timeout_ms");
  range(c.motion.position_tolerance_deg, 0.001, 10, "motion.position_tolerance_deg");
  range(c.motion.boot_timeout_ms, 0, 60000, "motion.boot_timeout_ms");
  range(c.shots.reshoots, 0, 20, "shots.reshoots");
  range(c.shots.min_sharpness_ratio, 0, 1, "shots.min_sharpness_ratio");
  range(c.shots.min_level, 0, 255, "shots.min_level");
  range(c.shots.max_level, c.shots.min_level, 255, "shots.max_level");
  range(c.shots.max_clipped, 0, 1, "shots.max_clipped");
  const std::string& backend = c.camera.backend;
  if (backend != "network" && backend != "opencv" && backend != "gphoto2" && backend != "gpio" &&
      backend != "folder") {
    fail("camera.backend", "must be network, opencv, gphoto2, gpio or folder (is \"" +
                               util::printable(backend, 40) + "\")");
  }
  if (backend == "opencv" && c.camera.source.empty()) {
    fail("camera.source", "is required by the opencv camera (a device, URL or file)");
  }
  if ((backend == "folder" || backend == "gpio") && c.camera.folder.empty()) {
    fail("camera.folder", "is required by the " + backend + " camera");
  }
  if (backend == "network" && c.camera.address.find(':') == std::string::npos) {
    fail("camera.address",
         "must be host:port (is \"" + util::printable(c.camera.address, 80) + "\")");
  }
  range(c.camera.gpio_line, 0, 1023, "camera.gpio_line");
  range(c.camera.pulse_ms, 1, 10000, "camera.pulse_ms");
  range(c.camera.timeout_ms, 100, 600000, "camera.timeout_ms");
}

}  // namespace config
