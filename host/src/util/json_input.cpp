#include "util/json_input.h"

#include "util/printable.h"

#include <cmath>
#include <limits>

namespace util {

nlohmann::json parse_json(std::string_view text, size_t max_bytes) {
  if (text.size() > max_bytes) {
    throw JsonInputError("JSON text of " + std::to_string(text.size()) + " bytes; at most " +
                         std::to_string(max_bytes) + " are accepted");
  }
  // The callback sees each value's depth as it starts; refusing there keeps the parser's own
  // stack and the tree it builds within kMaxJsonDepth.
  const auto bounded = [](int depth, nlohmann::json::parse_event_t event, nlohmann::json&) {
    if ((event == nlohmann::json::parse_event_t::object_start ||
         event == nlohmann::json::parse_event_t::array_start) &&
        depth >= kMaxJsonDepth) {
      throw JsonInputError("JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    }
    return true;
  };
  try {
    return nlohmann::json::parse(text, bounded);
  } catch (const nlohmann::json::exception& e) {  // parse_error, and out_of_range for 1e400
    throw JsonInputError(std::string("not JSON: ") + e.what());
  }
}

namespace {

const nlohmann::json* field(const nlohmann::json& object, const char* key, bool has_fallback) {
  if (!object.is_object()) throw JsonInputError("not a JSON object");
  const auto it = object.find(key);
  if (it == object.end() || (it->is_null() && has_fallback)) {
    if (has_fallback) return nullptr;
    throw JsonInputError(std::string("\"") + key + "\" is missing");
  }
  return &*it;
}

}  // namespace

int64_t json_integer(const nlohmann::json& object, const char* key, int64_t min, int64_t max,
                     std::optional<int64_t> fallback) {
  const nlohmann::json* value = field(object, key, fallback.has_value());
  if (!value) return *fallback;
  bool fits = false;
  int64_t number = 0;
  if (value->is_number_unsigned()) {
    const uint64_t u = value->get<uint64_t>();
    fits = u <= static_cast<uint64_t>(std::numeric_limits<int64_t>::max());
    number = static_cast<int64_t>(u);
  } else if (value->is_number_integer()) {
    number = value->get<int64_t>();
    fits = true;
  }
  if (!fits || number < min || number > max) {
    throw JsonInputError(std::string("\"") + key + "\" must be an integer in " +
                         std::to_string(min) + ".." + std::to_string(max) + ", not " +
                         util::printable(value->dump(), 40));
  }
  return number;
}

double json_number(const nlohmann::json& object, const char* key, std::optional<double> fallback) {
  const nlohmann::json* value = field(object, key, fallback.has_value());
  if (!value) return *fallback;
  if (!value->is_number() || !std::isfinite(value->get<double>())) {
    throw JsonInputError(std::string("\"") + key + "\" must be a number, not " +
                         util::printable(value->dump(), 40));
  }
  return value->get<double>();
}

}  // namespace util
