// Framing of one line on the wire, both directions:
//   [N<seq> ]<word>[ N<seq>][ key=value | bare]...[*<hh>]<LF or CR>
// <hh> is the CRC-8 of every byte before '*', as two hex digits. LineReader takes a byte at a
// time with a bounded buffer; LineWriter builds a line with its checksum into a fixed buffer.
#pragma once

#include "protocol/codes.h"
#include "protocol/platform.h"

namespace proto {

constexpr uint8_t kMaxCommandLine = 80;  // longest host-to-board line, without the line end
constexpr uint8_t kMaxBoardLine = 128;   // longest board-to-host line, with "*hh\n"
constexpr uint8_t kMaxFields = 12;       // fields after the word

// One token after the word: key=value, or a bare word (value == nullptr).
struct Field {
  const char* key;
  const char* value;
  uint8_t key_len;
  uint8_t value_len;

  // Case-insensitive key comparison.
  bool key_is(FlashStr name) const;
};

// A framed, checksum-verified line split into its parts; points into the reader's buffer.
struct Line {
  const char* word;
  uint8_t word_len;
  bool has_seq;
  bool has_checksum;
  uint16_t seq;
  uint8_t field_count;
  Field fields[kMaxFields];

  // Case-insensitive comparison of the first word.
  bool word_is(FlashStr name) const;
  // The field with this key, or nullptr.
  const Field* find(FlashStr key) const;
};

enum class FeedResult : uint8_t { kPending, kLine, kError };

// Incremental line parser over a caller-owned buffer of `capacity` characters.
class LineReader {
 public:
  LineReader(char* buffer, uint8_t capacity);

  // Takes one byte; kLine or kError when it ended a non-empty line.
  FeedResult feed(char c);
  // The line after kLine; valid until the next feed().
  const Line& line() const { return line_; }
  // The reason after kError.
  Error error() const { return error_; }
  // Drops a partly received line (after bytes were lost).
  void reset();

 private:
  FeedResult finish();
  FeedResult fail(Error e);
  bool split_fields(uint8_t start, uint8_t end);

  char* buffer_;
  uint8_t capacity_;
  uint8_t length_ = 0;
  bool overflow_ = false;
  bool bad_character_ = false;
  Error error_ = Error::kNone;
  Line line_{};
};

// A LineReader with its own storage.
template <uint8_t Capacity>
class LineReaderWithBuffer : public LineReader {
 public:
  LineReaderWithBuffer() : LineReader(storage_, Capacity) {}

 private:
  char storage_[Capacity];
};

// Builds one line with its checksum; separators are added between tokens.
class LineWriter {
 public:
  LineWriter(char* buffer, uint8_t capacity);

  // The first word, e.g. "ok", "err", "@done" or a command verb.
  LineWriter& word(FlashStr text);
  // A sequence number token "N<seq>".
  LineWriter& seq(uint16_t seq);
  // A bare word token.
  LineWriter& bare(FlashStr text);
  LineWriter& field(FlashStr key, int32_t value);
  LineWriter& field_milli(FlashStr key, int32_t milli);
  LineWriter& field(FlashStr key, FlashStr text);
  // A token copied from RAM (e.g. a key=value the user typed), without checks.
  LineWriter& raw(const char* text, uint8_t len);

  // Appends "*hh\n"; returns the line length, or 0 when it did not fit.
  uint8_t finish();

 private:
  void separate();
  void put(char c);
  void put_flash(FlashStr text);
  void put_key(FlashStr key);

  char* buffer_;
  uint8_t capacity_;
  uint8_t length_ = 0;
  bool overflow_ = false;
};

// Case-insensitive comparison of a RAM range with a flash string.
bool text_equals(const char* text, uint8_t len, FlashStr name);

}  // namespace proto
