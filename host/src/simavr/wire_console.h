// The host end of the serial protocol (protocol/PROTOCOL.md) over a SimulatedBoard's UART, in
// simulated time: frames commands with a sequence number and CRC-8 (proto::LineWriter), and
// parses what comes back with the same codec as scanhost (proto::LineReader, board::decode).
// For tests and benchmarks; scanhost's BoardClient is the client for real ports.
#pragma once

#include <stdint.h>

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "board/board_line.h"
#include "protocol/codes.h"
#include "simavr/simulated_board.h"

namespace avrsim {

struct ReceivedLine {
  uint64_t cycle = 0;                        // when its line end reached the host
  std::string raw;                           // as received, without the line end
  bool framed = false;                       // the codec accepted it (checksum, syntax)
  bool checksummed = false;                  // it carried a checksum (which matched, since framed)
  proto::Error error = proto::Error::kNone;  // why the codec rejected it
  board::BoardLine line;                     // decoded when framed

  const std::string& word() const { return line.word; }
  bool is_reply() const { return framed && (line.word == "ok" || line.word == "err"); }
  // The value of key=value, or nullopt.
  std::optional<std::string> field(const std::string& key) const;
};

class WireConsole {
 public:
  explicit WireConsole(SimulatedBoard& board);

  // "N<seq> <command>*<hh>\n", built with proto::LineWriter.
  static std::string frame(std::string_view command, uint16_t seq);
  // Sends a framed command with the next sequence number and returns that number.
  uint16_t send(std::string_view command);
  // Sends a framed command with this sequence number (a retransmission).
  void send_with_seq(std::string_view command, uint16_t seq);
  // Sends bytes as they are (a person typing, a real-time byte, garbage).
  void send_raw(std::string_view bytes);

  // Sends and waits for its reply; nullopt when none came within the timeout (simulated s).
  std::optional<ReceivedLine> command(std::string_view command, double timeout_s = 1.0);
  std::optional<ReceivedLine> wait_reply(uint16_t seq, double timeout_s = 1.0);
  // The first line not yet taken whose first word is `word` (e.g. "@done").
  std::optional<ReceivedLine> wait_event(std::string_view word, double timeout_s = 1.0);
  // The first line not yet taken that matches, running the board up to the timeout.
  std::optional<ReceivedLine> wait_for(const std::function<bool(const ReceivedLine&)>& match,
                                       double timeout_s);

  // Cycle at which the first byte of the command with this sequence number went on the wire.
  std::optional<uint64_t> sent_at(uint16_t seq) const;
  // Every complete line received so far, in order.
  const std::vector<ReceivedLine>& lines() const;
  // Everything received, bytes as they came.
  const std::string& received() const;
  void set_next_seq(uint16_t seq) { next_seq_ = seq; }

 private:
  struct State;
  SimulatedBoard& board_;
  std::shared_ptr<State> state_;
  uint64_t bytes_queued_ = 0;
  uint16_t next_seq_ = 1;
};

// Compact text of every line received, one per line, for test failure messages.
std::string transcript(const WireConsole& console);

}  // namespace avrsim
