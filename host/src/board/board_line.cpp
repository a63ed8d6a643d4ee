#include "board/board_line.h"

#include "protocol/fixed.h"

namespace board {

const std::string& BoardLine::get(const std::string& key) const {
  const auto it = fields.find(key);
  if (it == fields.end()) throw std::runtime_error("board line has no '" + key + "': " + raw);
  return it->second;
}

int64_t BoardLine::get_int(const std::string& key) const {
  const std::string& text = get(key);
  int32_t value;
  if (text.size() > 255 ||
      !proto::parse_int32(text.data(), static_cast<uint8_t>(text.size()), &value)) {
    throw std::runtime_error("board line has a malformed '" + key + "': " + raw);
  }
  return value;
}

double BoardLine::get_milli(const std::string& key) const {
  const std::string& text = get(key);
  int32_t value;
  if (text.size() > 255 ||
      !proto::parse_milli(text.data(), static_cast<uint8_t>(text.size()), &value)) {
    throw std::runtime_error("board line has a malformed '" + key + "': " + raw);
  }
  return value / 1000.0;
}

BoardLine decode(const proto::Line& line, const std::string& raw) {
  BoardLine out;
  out.word.assign(line.word, line.word_len);
  if (line.has_seq) out.seq = line.seq;
  for (uint8_t i = 0; i < line.field_count; ++i) {
    const proto::Field& f = line.fields[i];
    out.fields[std::string(f.key, f.key_len)] = f.value ? std::string(f.value, f.value_len) : "";
  }
  out.raw = raw;
  return out;
}

}  // namespace board
