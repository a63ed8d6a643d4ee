// One line from the board, decoded: a reply (`ok`, `err`) or an event (`@boot`, `@done`, ...).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

#include "protocol/line.h"

namespace board {

struct BoardLine {
  std::string word;
  std::optional<uint16_t> seq;
  std::map<std::string, std::string> fields;  // a bare word maps to ""
  std::string raw;                            // the line as received, without its end

  bool is_event() const { return !word.empty() && word[0] == '@'; }
  bool has(const std::string& key) const { return fields.count(key) != 0; }
  // The value of `key`; throws std::runtime_error naming the key and the line when absent.
  const std::string& get(const std::string& key) const;
  // `key` as an integer / as a milli-unit decimal in units; throws when absent or malformed.
  int64_t get_int(const std::string& key) const;
  double get_milli(const std::string& key) const;
};

// Converts a parsed protocol line into a BoardLine.
BoardLine decode(const proto::Line& line, const std::string& raw);

}  // namespace board
