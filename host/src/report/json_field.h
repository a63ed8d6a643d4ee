// metrics.json read leniently, as a report must: a key that is missing or of another type reads
// as null (or no number), so that the page of a partial run shows what there is.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>

namespace report {

// object[key], or a null when `object` is not an object or lacks the key.
inline const nlohmann::json& field(const nlohmann::json& object, const char* key) {
  static const nlohmann::json null;
  return object.is_object() && object.contains(key) ? object[key] : null;
}

inline std::optional<double> number_field(const nlohmann::json& object, const char* key) {
  const nlohmann::json& v = field(object, key);
  return v.is_number() ? std::optional<double>(v.get<double>()) : std::nullopt;
}

}  // namespace report
