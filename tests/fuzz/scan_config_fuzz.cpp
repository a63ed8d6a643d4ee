// libFuzzer target: scan.toml text (the settings of `scanhost scan`) read over the defaults, then
// checked. parse_scan_config() and validate() may refuse it only with config::ConfigError; any
// other exception, a crash, a hang or a sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "config/scan_config.h"

namespace {

void require(bool condition) {
  if (!condition) abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  config::ScanConfig cfg;
  try {
    config::parse_scan_config(text, "fuzz", &cfg);
  } catch (const config::ConfigError&) {
    return 0;
  }
  try {
    config::validate(cfg);
  } catch (const config::ConfigError&) {
    return 0;
  }
  // A configuration that passed validate() is within the ranges it promises.
  require(cfg.images >= 1 && cfg.images <= 3600);
  require(cfg.direction == 1 || cfg.direction == -1);
  require(cfg.mode == "step" || cfg.mode == "continuous");
  require(cfg.shots.min_level <= cfg.shots.max_level);
  return 0;
}
