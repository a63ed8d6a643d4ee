#include "board/board_client.h"

#include <random>

#include "protocol/codes.h"
#include "util/printable.h"

namespace board {
namespace {

constexpr size_t kMaxCommandText = 64;  // leaves room for "N65535 " and "*hh" in a command line
constexpr size_t kMaxRawLine = 512;     // garbage without line ends is not kept beyond this

uint16_t random_seq() {
  std::random_device device;
  return static_cast<uint16_t>(std::uniform_int_distribution<int>(1, 65535)(device));
}

void check_command_text(const std::string& text) {
  if (text.empty() || text.size() > kMaxCommandText) {
    throw std::invalid_argument("command must be 1 to " + std::to_string(kMaxCommandText) +
                                " characters");
  }
  // The board acts on a real-time byte wherever it appears, so none may hide in a command.
  for (char c : text) {
    const bool realtime = c == proto::kRealtimeStatus || c == proto::kRealtimeStop ||
                          c == proto::kRealtimeResume || c == proto::kRealtimeReset;
    if (c < 0x20 || c > 0x7E || c == '*' || realtime) {
      throw std::invalid_argument("command '" + text +
                                  "' contains a character the protocol reserves");
    }
  }
}

// What an `err` code means (PROTOCOL.md), for the person reading the message; "" when unknown.
std::string meaning(int code) {
  if (code <= 0 || code > 255) return "";
  switch (static_cast<proto::Error>(code)) {
    case proto::Error::kLineTooLong:
      return "the line is too long";
    case proto::Error::kBadChecksum:
      return "the line arrived damaged (checksum)";
    case proto::Error::kBadCharacter:
      return "the line holds a byte outside printable ASCII";
    case proto::Error::kBadSyntax:
      return "the line is malformed";
    case proto::Error::kUnknownCommand:
      return "the firmware has no such command";
    case proto::Error::kMissingArgument:
      return "a required argument is missing";
    case proto::Error::kBadArgument:
      return "an argument is unknown, repeated or one too many";
    case proto::Error::kBadValue:
      return "a value is not a number of the right form";
    case proto::Error::kOutOfRange:
      return "a value is out of range";
    case proto::Error::kBusy:
      return "a motion is still running";
    case proto::Error::kAlarmLocked:
      return "an alarm is latched";
    case proto::Error::kWrongState:
      return "not allowed in the board's present state";
    case proto::Error::kRxOverflow:
      return "the board's receive buffer overflowed";
    case proto::Error::kNotSupported:
      return "the configured hardware lacks it";
    case proto::Error::kStorage:
      return "the EEPROM did not keep the configuration";
    case proto::Error::kNone:
      break;
  }
  return "";
}

}  // namespace

BoardError::BoardError(int code, const std::string& text, const std::string& command)
    : std::runtime_error("board refused '" + command + "': error " + std::to_string(code) + " " +
                         util::printable(text, 200)),
      code_(code) {}

BoardClient::BoardClient(serial::ByteStream& stream, ClientOptions options)
    : stream_(stream), options_(options), seq_(options.first_seq.value_or(random_seq())) {}

std::optional<BoardLine> BoardClient::read_line(Clock::time_point deadline, bool until_damage) {
  for (;;) {
    while (!pending_bytes_.empty()) {
      const char c = pending_bytes_.front();
      pending_bytes_.erase(0, 1);
      const bool line_end = c == '\n' || c == '\r';
      if (!line_end && current_raw_.size() < kMaxRawLine) current_raw_ += c;
      const proto::FeedResult result = reader_.feed(c);
      if (result == proto::FeedResult::kLine && options_.require_checksum &&
          !reader_.line().has_checksum) {
        damaged_seen_ = true;
        if (on_damaged_)
          on_damaged_(current_raw_);  // its '*' was lost: nothing vouches for the rest
        current_raw_.clear();
        if (until_damage) return std::nullopt;
        continue;
      }
      if (result == proto::FeedResult::kLine) {
        BoardLine line = decode(reader_.line(), current_raw_);
        current_raw_.clear();
        return line;
      }
      if (result == proto::FeedResult::kError) {
        damaged_seen_ = true;
        if (on_damaged_) on_damaged_(current_raw_);
      }
      if (line_end) current_raw_.clear();
      if (result == proto::FeedResult::kError && until_damage) return std::nullopt;
    }
    const auto remaining =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (remaining <= 0) return std::nullopt;
    pending_bytes_ = stream_.read(256, static_cast<int>(remaining));
  }
}

BoardLine BoardClient::command(const std::string& text) {
  check_command_text(text);
  seq_ = static_cast<uint16_t>(seq_ + 1);
  char buffer[proto::kMaxCommandLine + 1];
  proto::LineWriter writer(buffer, sizeof buffer);
  writer.seq(seq_).raw(text.data(), static_cast<uint8_t>(text.size()));
  const uint8_t length = writer.finish();
  if (length == 0)
    throw std::invalid_argument("command '" + text + "' does not fit a protocol line");
  const std::string line(buffer, length);

  // A silent try may mean the board is gone, so those are few; a try that saw damage (a line that
  // failed its checksum, or the board's `err` for our damaged line) proves the board answers on a
  // noisy line: it is sent again at once, up to damaged_retries times (a 120-character reply at
  // 1 % damaged bytes arrives whole only about 3 tries in 10).
  int silent = 0;
  int damaged = 0;
  for (bool first = true;; first = false) {
    if (!first) ++retransmissions_;
    stream_.write(line);
    damaged_seen_ = false;
    const auto deadline = Clock::now() + std::chrono::milliseconds(options_.reply_timeout_ms);
    bool our_line_damaged = false;
    while (std::optional<BoardLine> reply = read_line(deadline, true)) {
      if (reply->is_event()) {
        events_.push_back(std::move(*reply));
        continue;
      }
      if (reply->word == "err" && !reply->seq) {  // our line arrived damaged: send it again
        our_line_damaged = true;
        break;
      }
      if (reply->seq != seq_) continue;  // a late answer to an earlier try
      if (reply->word == "ok") return std::move(*reply);
      if (reply->word == "err") {
        // Not sent again: a line damaged on the way fails its checksum and is answered without
        // a sequence number (above), so an err for this sequence is the board's verdict on the
        // command itself (out_of_range, busy, ...). Turntable::send retries the few codes that
        // an unchecked (checksum marker lost) damaged line can also produce.
        const int code = reply->has("code") ? static_cast<int>(reply->get_int("code")) : -1;
        const std::string why = meaning(code);
        std::string msg = reply->has("msg") ? reply->get("msg") : reply->raw;
        if (!why.empty()) msg += " (" + why + ")";
        throw BoardError(code, msg, text);
      }
    }
    const bool saw_damage = our_line_damaged || damaged_seen_;
    if (saw_damage ? ++damaged > options_.damaged_retries : ++silent > options_.retries) break;
  }
  throw ProtocolError("no reply from the board to '" + text + "' after " +
                      std::to_string(silent + damaged) + " tries (" + std::to_string(silent) +
                      " silent for " + std::to_string(options_.reply_timeout_ms) + " ms, " +
                      std::to_string(damaged) + " damaged)");
}

std::optional<BoardLine> BoardClient::next_event(int timeout_ms) {
  if (!events_.empty()) {
    BoardLine event = std::move(events_.front());
    events_.pop_front();
    return event;
  }
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  while (std::optional<BoardLine> line = read_line(deadline)) {
    if (line->is_event()) return line;  // replies arriving now belong to no command: stale
  }
  return std::nullopt;
}

BoardLine BoardClient::wait_event(const std::string& word, std::optional<uint16_t> seq,
                                  int timeout_ms) {
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  const auto matches = [&](const BoardLine& e) { return e.word == word && (!seq || e.seq == seq); };
  for (auto it = events_.begin(); it != events_.end(); ++it) {
    if (matches(*it)) {
      BoardLine event = std::move(*it);
      events_.erase(it);
      return event;
    }
  }
  while (std::optional<BoardLine> line = read_line(deadline)) {
    if (!line->is_event()) continue;  // a reply with no command waiting: stale
    if (matches(*line)) return std::move(*line);
    if (line->word == "@alarm" && word != "@alarm") {
      throw BoardError(line->has("code") ? static_cast<int>(line->get_int("code")) : -1, line->raw,
                       "waiting for " + word);
    }
    events_.push_back(std::move(*line));
  }
  throw ProtocolError("no " + word + (seq ? " N" + std::to_string(*seq) : "") +
                      " from the board within " + std::to_string(timeout_ms) + " ms");
}

void BoardClient::realtime(char byte) {
  stream_.write(std::string(1, byte));
}

BoardLine BoardClient::wait_for_boot(int timeout_ms) {
  BoardLine boot = wait_event("@boot", std::nullopt, timeout_ms);
  events_.clear();  // anything before the banner came from the board's previous life
  if (boot.get_int("proto") != proto::kProtocolVersion) {
    throw ProtocolError("the board speaks protocol v" + boot.get("proto") +
                        " but scanhost speaks v" + std::to_string(proto::kProtocolVersion) +
                        ": flash the matching firmware with `cmake --build build --target flash` "
                        "(configure with -DFLASH_PORT=<port>)");
  }
  return boot;
}

}  // namespace board
