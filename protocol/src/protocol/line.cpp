#include "protocol/line.h"

#include "protocol/crc8.h"
#include "protocol/fixed.h"

namespace proto {
namespace {

char lower(char c) {
  return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
}

int8_t hex_value(char c) {
  if (c >= '0' && c <= '9') return static_cast<int8_t>(c - '0');
  c = lower(c);
  if (c >= 'a' && c <= 'f') return static_cast<int8_t>(c - 'a' + 10);
  return -1;
}

const char kHexDigits[] = "0123456789ABCDEF";

// True for "N<1-5 digits>" with a value below 65536.
bool parse_seq_token(const char* s, uint8_t len, uint16_t* seq) {
  if (len < 2 || len > 6 || (s[0] != 'N' && s[0] != 'n')) return false;
  int32_t value;
  for (uint8_t i = 1; i < len; ++i) {
    if (s[i] < '0' || s[i] > '9') return false;
  }
  if (!parse_int32(s + 1, static_cast<uint8_t>(len - 1), &value) || value > 65535) return false;
  *seq = static_cast<uint16_t>(value);
  return true;
}

}  // namespace

bool text_equals(const char* text, uint8_t len, FlashStr name) {
  uint8_t i = 0;
  for (; i < len; ++i) {
    const char expected = flash_char(name, i);
    if (expected == '\0' || lower(text[i]) != lower(expected)) return false;
  }
  return flash_char(name, i) == '\0';
}

bool Field::key_is(FlashStr name) const {
  return text_equals(key, key_len, name);
}

bool Line::word_is(FlashStr name) const {
  return text_equals(word, word_len, name);
}

const Field* Line::find(FlashStr key) const {
  for (uint8_t i = 0; i < field_count; ++i) {
    if (fields[i].key_is(key)) return &fields[i];
  }
  return nullptr;
}

LineReader::LineReader(char* buffer, uint8_t capacity) : buffer_(buffer), capacity_(capacity) {}

FeedResult LineReader::feed(char c) {
  if (c == '\n' || c == '\r') return finish();
  if (c == '\t') c = ' ';
  if (c < 0x20 || c > 0x7E) {
    bad_character_ = true;
    return FeedResult::kPending;
  }
  if (length_ >= capacity_) {
    overflow_ = true;  // keep discarding until the line end, then report once
    return FeedResult::kPending;
  }
  buffer_[length_++] = c;
  return FeedResult::kPending;
}

void LineReader::reset() {
  length_ = 0;
  overflow_ = false;
  bad_character_ = false;
}

FeedResult LineReader::fail(Error e) {
  error_ = e;
  return FeedResult::kError;
}

FeedResult LineReader::finish() {
  const uint8_t length = length_;
  const bool overflow = overflow_;
  const bool bad_character = bad_character_;
  length_ = 0;
  overflow_ = false;
  bad_character_ = false;
  if (overflow) return fail(Error::kLineTooLong);
  if (bad_character) return fail(Error::kBadCharacter);

  uint8_t end = length;
  line_.has_checksum = false;
  for (uint8_t i = 0; i < length; ++i) {
    if (buffer_[i] != '*') continue;
    if (length - i != 3) return fail(Error::kBadSyntax);
    const int8_t high = hex_value(buffer_[i + 1]);
    const int8_t low = hex_value(buffer_[i + 2]);
    if (high < 0 || low < 0) return fail(Error::kBadSyntax);
    if (crc8(buffer_, i) != static_cast<uint8_t>(high << 4 | low)) return fail(Error::kBadChecksum);
    line_.has_checksum = true;
    end = i;
    break;
  }
  uint8_t pos = 0;
  while (pos < end && buffer_[pos] == ' ') ++pos;
  if (pos == end) return FeedResult::kPending;  // blank line: nothing to answer
  return split_fields(pos, end) ? FeedResult::kLine : FeedResult::kError;
}

bool LineReader::split_fields(uint8_t pos, uint8_t end) {
  line_.has_seq = false;
  line_.word = nullptr;
  line_.word_len = 0;
  line_.field_count = 0;
  uint8_t token_index = 0;
  while (pos < end) {
    const uint8_t start = pos;
    while (pos < end && buffer_[pos] != ' ') ++pos;
    const char* token = buffer_ + start;
    const uint8_t len = static_cast<uint8_t>(pos - start);
    while (pos < end && buffer_[pos] == ' ') ++pos;

    // The sequence number may stand before or right after the word.
    uint16_t seq;
    if (token_index < 2 && !line_.has_seq && parse_seq_token(token, len, &seq)) {
      line_.has_seq = true;
      line_.seq = seq;
    } else if (line_.word == nullptr) {
      line_.word = token;
      line_.word_len = len;
    } else {
      if (line_.field_count == kMaxFields) {
        error_ = Error::kBadArgument;
        return false;
      }
      Field& field = line_.fields[line_.field_count++];
      field.key = token;
      field.key_len = len;
      field.value = nullptr;
      field.value_len = 0;
      for (uint8_t i = 0; i < len; ++i) {
        if (token[i] != '=') continue;
        field.key_len = i;
        field.value = token + i + 1;
        field.value_len = static_cast<uint8_t>(len - i - 1);
        break;
      }
      if (field.key_len == 0 || (field.value != nullptr && field.value_len == 0)) {
        error_ = Error::kBadSyntax;
        return false;
      }
    }
    ++token_index;
  }
  if (line_.word == nullptr) {
    error_ = Error::kBadSyntax;
    return false;
  }
  return true;
}

LineWriter::LineWriter(char* buffer, uint8_t capacity) : buffer_(buffer), capacity_(capacity) {}

void LineWriter::put(char c) {
  // Four bytes stay free for "*hh\n".
  if (length_ + 4 >= capacity_) {
    overflow_ = true;
    return;
  }
  buffer_[length_++] = c;
}

void LineWriter::put_flash(FlashStr text) {
  for (size_t i = 0;; ++i) {
    const char c = flash_char(text, i);
    if (c == '\0') return;
    put(c);
  }
}

void LineWriter::separate() {
  if (length_ > 0) put(' ');
}

void LineWriter::put_key(FlashStr key) {
  separate();
  put_flash(key);
  put('=');
}

LineWriter& LineWriter::word(FlashStr text) {
  separate();
  put_flash(text);
  return *this;
}

LineWriter& LineWriter::seq(uint16_t seq) {
  separate();
  put('N');
  char digits[11];
  const uint8_t n = format_int32(digits, seq);
  for (uint8_t i = 0; i < n; ++i) put(digits[i]);
  return *this;
}

LineWriter& LineWriter::bare(FlashStr text) {
  return word(text);
}

LineWriter& LineWriter::field(FlashStr key, int32_t value) {
  put_key(key);
  char digits[11];
  const uint8_t n = format_int32(digits, value);
  for (uint8_t i = 0; i < n; ++i) put(digits[i]);
  return *this;
}

LineWriter& LineWriter::field_milli(FlashStr key, int32_t milli) {
  put_key(key);
  char digits[12];
  const uint8_t n = format_milli(digits, milli);
  for (uint8_t i = 0; i < n; ++i) put(digits[i]);
  return *this;
}

LineWriter& LineWriter::field(FlashStr key, FlashStr text) {
  put_key(key);
  put_flash(text);
  return *this;
}

LineWriter& LineWriter::raw(const char* text, uint8_t len) {
  separate();
  for (uint8_t i = 0; i < len; ++i) put(text[i]);
  return *this;
}

uint8_t LineWriter::finish() {
  if (overflow_) return 0;
  const uint8_t crc = crc8(buffer_, length_);
  buffer_[length_++] = '*';
  buffer_[length_++] = kHexDigits[crc >> 4];
  buffer_[length_++] = kHexDigits[crc & 0x0F];
  buffer_[length_++] = '\n';
  return length_;
}

}  // namespace proto
