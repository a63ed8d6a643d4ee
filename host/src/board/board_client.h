// The host end of the serial protocol (protocol/PROTOCOL.md): one command in flight, each with a
// sequence number and checksum, retransmitted on timeout or when the board reports it damaged;
// events kept in order for whoever waits for them.
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include "board/board_line.h"
#include "serial/serial_port.h"

namespace board {

// The board answered `err`.
class BoardError : public std::runtime_error {
 public:
  BoardError(int code, const std::string& text, const std::string& command);
  int code() const { return code_; }

 private:
  int code_;
};

// The exchange itself failed: no valid reply after every retry, or an incompatible board.
class ProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ClientOptions {
  int reply_timeout_ms = 500;    // per try; PROTOCOL.md gives the board's worst-case latency
  int retries = 4;               // retransmissions after silent tries (no reply within the timeout)
  int damaged_retries = 30;      // retransmissions after a damaged line: the board does answer
  bool require_checksum = true;  // the firmware checksums every line: one without is damaged
  std::optional<uint16_t> first_seq;  // default: random, so a restarted host never repeats the
                                      // board's last sequence number by chance of a fixed start
};

class BoardClient {
 public:
  explicit BoardClient(serial::ByteStream& stream, ClientOptions options = {});

  // Waits for the `@boot` banner and checks the protocol version; throws ProtocolError with the
  // command that flashes matching firmware when it differs.
  BoardLine wait_for_boot(int timeout_ms);
  // Sends one command (verb and arguments, e.g. "MOVE deg=4.5") and returns its `ok` reply.
  // Throws BoardError for `err`, ProtocolError when no reply comes after every retry.
  BoardLine command(const std::string& text);
  // The sequence number of the last command sent.
  uint16_t last_seq() const { return seq_; }
  // The next event (queued or arriving within timeout_ms), or nullopt.
  std::optional<BoardLine> next_event(int timeout_ms);
  // Waits for event `word` (with sequence `seq` when given); other events stay queued in order.
  // Throws ProtocolError on timeout; an `@alarm` arriving meanwhile throws BoardError.
  BoardLine wait_event(const std::string& word, std::optional<uint16_t> seq, int timeout_ms);
  // Sends a real-time byte (`?`, `!`, Ctrl-X), which the board acts on at once.
  void realtime(char byte);
  // Called for each line that failed framing (damaged on the wire): for logs and counters.
  void on_damaged_line(std::function<void(const std::string&)> callback) {
    on_damaged_ = std::move(callback);
  }
  // Number of retransmissions so far.
  int retransmissions() const { return retransmissions_; }

 private:
  using Clock = std::chrono::steady_clock;
  // The next whole line before `deadline`; with until_damage, nullopt at the first damaged line
  // (most likely the reply being waited for: no use waiting out the try).
  std::optional<BoardLine> read_line(Clock::time_point deadline, bool until_damage = false);

  serial::ByteStream& stream_;
  ClientOptions options_;
  uint16_t seq_;
  proto::LineReaderWithBuffer<proto::kMaxBoardLine> reader_;
  std::string pending_bytes_;
  std::string current_raw_;
  std::deque<BoardLine> events_;
  std::function<void(const std::string&)> on_damaged_;
  int retransmissions_ = 0;
  bool damaged_seen_ = false;  // a line failed framing since the last command line was written
};

}  // namespace board
