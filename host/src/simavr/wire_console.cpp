#include "simavr/wire_console.h"

#include <stdexcept>

#include "protocol/line.h"

namespace avrsim {

struct WireConsole::State {
  proto::LineReaderWithBuffer<proto::kMaxBoardLine> reader;
  std::string raw;
  std::string partial;
  std::vector<ReceivedLine> lines;
  std::vector<bool> taken;
  uint64_t bytes_started = 0;
  std::map<uint64_t, uint16_t> first_byte_of;  // byte index on the wire -> sequence number
  std::map<uint16_t, uint64_t> sent_cycle;

  // One byte from the board: completes a line at its end, as BoardClient does.
  void receive(uint64_t cycle, uint8_t byte) {
    raw.push_back(static_cast<char>(byte));
    const proto::FeedResult result = reader.feed(static_cast<char>(byte));
    if (byte != '\n' && byte != '\r') {
      partial.push_back(static_cast<char>(byte));
      return;
    }
    if (result == proto::FeedResult::kPending) {  // blank line, or the LF of a CR LF
      partial.clear();
      return;
    }
    ReceivedLine line;
    line.cycle = cycle;
    line.raw = std::move(partial);
    partial.clear();
    if (result == proto::FeedResult::kLine) {
      line.framed = true;
      line.checksummed = reader.line().has_checksum;
      line.line = board::decode(reader.line(), line.raw);
    } else {
      line.error = reader.error();
    }
    lines.push_back(std::move(line));
    taken.push_back(false);
  }
};

std::optional<std::string> ReceivedLine::field(const std::string& key) const {
  const auto it = line.fields.find(key);
  if (it == line.fields.end()) return {};
  return it->second;
}

WireConsole::WireConsole(SimulatedBoard& board) : board_(board), state_(std::make_shared<State>()) {
  board_.on_uart_output(
      [state = state_](uint64_t cycle, uint8_t byte) { state->receive(cycle, byte); });
  board_.on_uart_input([state = state_](uint64_t cycle, uint8_t) {
    auto first = state->first_byte_of.find(state->bytes_started++);
    if (first == state->first_byte_of.end()) return;
    state->sent_cycle[first->second] = cycle;
    state->first_byte_of.erase(first);
  });
}

std::string WireConsole::frame(std::string_view command, uint16_t seq) {
  // The command's text goes in as one raw token; too long a line is sent with send_raw().
  char buffer[proto::kMaxCommandLine + 1];  // the reader's limit, "*hh" included, plus LF
  proto::LineWriter writer(buffer, sizeof buffer);
  if (command.size() <= proto::kMaxCommandLine) {
    writer.seq(seq).raw(command.data(), static_cast<uint8_t>(command.size()));
  }
  const uint8_t length = command.size() <= proto::kMaxCommandLine ? writer.finish() : 0;
  if (length == 0) {
    throw std::invalid_argument("command longer than a protocol line: " + std::string(command));
  }
  return std::string(buffer, length);
}

uint16_t WireConsole::send(std::string_view command) {
  const uint16_t seq = next_seq_++;
  send_with_seq(command, seq);
  return seq;
}

void WireConsole::send_with_seq(std::string_view command, uint16_t seq) {
  state_->first_byte_of[bytes_queued_] = seq;
  send_raw(frame(command, seq));
}

void WireConsole::send_raw(std::string_view bytes) {
  bytes_queued_ += bytes.size();
  board_.uart_send(bytes);
}

std::optional<ReceivedLine> WireConsole::command(std::string_view command, double timeout_s) {
  return wait_reply(send(command), timeout_s);
}

std::optional<ReceivedLine> WireConsole::wait_reply(uint16_t seq, double timeout_s) {
  return wait_for([seq](const ReceivedLine& l) { return l.is_reply() && l.line.seq == seq; },
                  timeout_s);
}

std::optional<ReceivedLine> WireConsole::wait_event(std::string_view word, double timeout_s) {
  return wait_for([word](const ReceivedLine& l) { return l.framed && l.word() == word; },
                  timeout_s);
}

std::optional<ReceivedLine> WireConsole::wait_for(
    const std::function<bool(const ReceivedLine&)>& match, double timeout_s) {
  State& state = *state_;
  std::optional<size_t> found;
  size_t checked = 0;
  auto scan = [&] {
    for (; checked < state.lines.size(); ++checked) {
      if (!state.taken[checked] && match(state.lines[checked])) {
        found = checked;
        return true;
      }
    }
    return false;
  };
  if (!scan()) board_.run_until(scan, SimulatedBoard::cycles_of(timeout_s));
  if (!found) return {};
  state.taken[*found] = true;
  return state.lines[*found];
}

std::optional<uint64_t> WireConsole::sent_at(uint16_t seq) const {
  auto it = state_->sent_cycle.find(seq);
  if (it == state_->sent_cycle.end()) return {};
  return it->second;
}

const std::vector<ReceivedLine>& WireConsole::lines() const {
  return state_->lines;
}

const std::string& WireConsole::received() const {
  return state_->raw;
}

std::string transcript(const WireConsole& console) {
  std::string text;
  for (const ReceivedLine& line : console.lines()) {
    text += "  " + std::to_string(line.cycle) + (line.framed ? "  " : " !") + line.raw + "\n";
  }
  return text.empty() ? "  (nothing received)\n" : text;
}

}  // namespace avrsim
