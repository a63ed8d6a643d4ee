#include "test_board.h"

#include <cstdio>
#include <cstdlib>

#include "firmware.h"
#include "protocol/crc8.h"
#include "protocol/fixed.h"
#include "protocol/line.h"

namespace test {

std::string Msg::get(const std::string& key) const {
  auto it = kv.find(key);
  return it == kv.end() ? std::string() : it->second;
}

long Msg::num(const std::string& key) const {
  EXPECT_TRUE(has(key)) << "no " << key << " in: " << raw;
  return std::strtol(get(key).c_str(), nullptr, 10);
}

long Msg::milli(const std::string& key) const {
  EXPECT_TRUE(has(key)) << "no " << key << " in: " << raw;
  int32_t v = 0;
  const std::string text = get(key);
  EXPECT_TRUE(proto::parse_milli(text.data(), static_cast<uint8_t>(text.size()), &v)) << raw;
  return v;
}

std::string framed(const std::string& body) {
  char tail[8];
  std::snprintf(tail, sizeof tail, "*%02X\n", proto::crc8(body.data(), body.size()));
  return body + tail;
}

Board::Board(bool keep_eeprom, bool watchdog_reset) {
  fake_hal::reset(keep_eeprom);
  fake_hal::set_watchdog_reset(watchdog_reset);
  firmware::setup();
  collect();
}

void Board::collect() {
  partial_ += fake_hal::take_output();
  size_t end;
  while ((end = partial_.find('\n')) != std::string::npos) {
    const std::string raw = partial_.substr(0, end + 1);
    partial_.erase(0, end + 1);
    if (raw == "\n") continue;  // the line end the banner starts with
    proto::LineReaderWithBuffer<proto::kMaxBoardLine> reader;
    proto::FeedResult r = proto::FeedResult::kPending;
    for (char c : raw) r = reader.feed(c);
    EXPECT_EQ(r, proto::FeedResult::kLine) << "malformed line from the board: " << raw;
    if (r != proto::FeedResult::kLine) continue;
    EXPECT_TRUE(reader.line().has_checksum) << raw;
    const proto::Line& line = reader.line();
    Msg m;
    m.raw = raw.substr(0, raw.size() - 1);
    m.word.assign(line.word, line.word_len);
    m.has_seq = line.has_seq;
    if (line.has_seq) m.seq = line.seq;
    for (uint8_t i = 0; i < line.field_count; ++i) {
      const proto::Field& f = line.fields[i];
      const std::string key(f.key, f.key_len);
      if (f.value) {
        m.kv[key] = std::string(f.value, f.value_len);
      } else {
        m.bare.push_back(key);
      }
    }
    lines_.push_back(m);
  }
}

void Board::bytes(const std::string& raw) {
  for (char c : raw) firmware::on_serial_byte(static_cast<uint8_t>(c));
}

void Board::run_ms(uint32_t ms) {
  for (uint32_t i = 0; i < ms; ++i) {
    fake_hal::advance_ms(1);
    collect();
  }
}

Msg Board::command(const std::string& body, bool with_checksum) {
  bytes(with_checksum ? framed(body) : body + "\n");
  for (int ms = 0; ms < 100; ++ms) {
    run_ms(1);
    for (auto it = lines_.begin(); it != lines_.end(); ++it) {
      if (it->word == "ok" || it->word == "err") {
        Msg reply = *it;
        lines_.erase(it);
        return reply;
      }
    }
  }
  ADD_FAILURE() << "no reply to " << body;
  return Msg{};
}

Msg Board::wait_event(const std::string& word, uint32_t max_ms) {
  for (uint32_t ms = 0; ms <= max_ms; ++ms) {
    for (auto it = lines_.begin(); it != lines_.end(); ++it) {
      if (it->word == word) {
        Msg m = *it;
        lines_.erase(it);
        return m;
      }
    }
    run_ms(1);
  }
  ADD_FAILURE() << "no " << word << " within " << max_ms << " ms";
  return Msg{};
}

std::vector<Msg> Board::take(const std::string& word) {
  std::vector<Msg> out, rest;
  for (Msg& m : lines_) (m.word == word ? out : rest).push_back(m);
  lines_.swap(rest);
  return out;
}

Msg Board::status() {
  return command("STATUS");
}

}  // namespace test
