// JSON that comes from outside scanhost (camera replies, scan folders, calibration files) parsed
// with bounds: nlohmann's dump() and comparisons recurse once per nesting level, so an input
// 100,000 levels deep would overflow the stack long after parsing succeeded.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace util {

constexpr int kMaxJsonDepth = 64;  // deeper than anything scanhost or a camera writes

class JsonInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parses one JSON text of at most max_bytes and kMaxJsonDepth levels. Throws JsonInputError
// saying which bound was passed, or where the text stops being JSON (a number beyond a double
// included).
nlohmann::json parse_json(std::string_view text, size_t max_bytes);

// object[key] as an integer in min..max, or `fallback` when the key is absent and there is one.
// nlohmann's get<int>() would cast 1e10 (undefined) and cut 4294967298 to 2; this refuses a
// float, a string, anything out of range, naming the key.
int64_t json_integer(const nlohmann::json& object, const char* key, int64_t min, int64_t max,
                     std::optional<int64_t> fallback = std::nullopt);

// object[key] as a finite number, or `fallback` when absent and there is one.
double json_number(const nlohmann::json& object, const char* key,
                   std::optional<double> fallback = std::nullopt);

}  // namespace util
