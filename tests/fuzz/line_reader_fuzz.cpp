// libFuzzer target: arbitrary bytes into the line parser must never crash, hang, read or write
// out of bounds, and every line it accepts must satisfy the framing's invariants.
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>

#include "protocol/crc8.h"
#include "protocol/line.h"

namespace {

constexpr uint8_t kCapacity = proto::kMaxCommandLine;
char storage[kCapacity];

void require(bool condition) {
  if (!condition) abort();
}

bool inside(const char* p, uint8_t len) {
  return p >= storage && p + len <= storage + kCapacity;
}

void check_line(const proto::Line& line) {
  require(line.word != nullptr && line.word_len > 0 && inside(line.word, line.word_len));
  require(line.field_count <= proto::kMaxFields);
  for (uint8_t i = 0; i < line.word_len; ++i) require(line.word[i] != ' ');
  for (uint8_t i = 0; i < line.field_count; ++i) {
    const proto::Field& f = line.fields[i];
    require(f.key_len > 0 && inside(f.key, f.key_len));
    for (uint8_t k = 0; k < f.key_len; ++k) require(f.key[k] != ' ' && f.key[k] != '=');
    if (f.value != nullptr) {
      require(f.value_len > 0 && inside(f.value, f.value_len));
      require(f.value == f.key + f.key_len + 1);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  proto::LineReader reader(storage, kCapacity);
  for (size_t i = 0; i < size; ++i) {
    const proto::FeedResult result = reader.feed(static_cast<char>(data[i]));
    if (result == proto::FeedResult::kLine) check_line(reader.line());
    if (result == proto::FeedResult::kError) require(reader.error() != proto::Error::kNone);
  }
  // Whatever came before, a well-formed line must parse afterwards: no state survives a line end.
  const char good[] = "\nN7 INFO*";
  for (const char c : good) {
    if (c != '\0') reader.feed(c);
  }
  const uint8_t crc = proto::crc8("N7 INFO", 7);
  const char hex[] = "0123456789ABCDEF";
  reader.feed(hex[crc >> 4]);
  reader.feed(hex[crc & 0xF]);
  require(reader.feed('\n') == proto::FeedResult::kLine);
  require(reader.line().has_seq && reader.line().seq == 7 &&
          reader.line().word_is(PROTO_STR("INFO")));
  return 0;
}
