#include "capture/turntable.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <thread>

#include "protocol/codes.h"
#include "serial/pty_port.h"
#include "util/printable.h"

namespace capture {
namespace {

using Clock = std::chrono::steady_clock;

class SerialLink : public Link {
 public:
  SerialLink(std::string port, int baud) : port_(std::move(port)), baud_(baud) {}
  serial::ByteStream& open() override {
    stream_.reset();  // close the old descriptor before the device comes back
    stream_ = serial::open_port(port_, baud_);
    return *stream_;
  }
  std::string describe() const override { return port_; }

 private:
  std::string port_;
  int baud_;
  std::unique_ptr<serial::ByteStream> stream_;
};

// Milli-unit decimal as the protocol writes it.
std::string milli(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", value);
  return text;
}

}  // namespace

std::unique_ptr<Link> make_serial_link(const std::string& port, int baud) {
  return std::make_unique<SerialLink>(port, baud);
}

Turntable::Turntable(std::unique_ptr<Link> link, TurntableOptions options)
    : link_(std::move(link)), options_(std::move(options)) {}

int Turntable::retransmissions() const {
  return retransmissions_before_ + (client_ ? client_->retransmissions() : 0);
}

// Nothing has moved yet, so a port that vanishes while connecting is only waited for (no
// re-homing); until it vanished once, a port that cannot be opened is an error at once.
std::string Turntable::connect(uint16_t continued_session) {
  const auto deadline = Clock::now() + std::chrono::milliseconds(options_.reconnect_timeout_ms);
  bool vanished = false;
  for (;;) {
    try {
      open_client();
      if (continued_session != 0) {
        session_ = continued_session;
        try {
          session_continued_ = !session_lost();
        } catch (const board::BoardError&) {  // a firmware without SESSION cannot prove it
          session_continued_ = false;
        }
        if (session_continued_) return identity_;
      }
      claim_session();
      return identity_;
    } catch (const serial::PortVanished&) {
      if (!vanished)
        spdlog::warn("the board's port {} vanished while connecting: waiting", link_->describe());
      vanished = true;
    } catch (const serial::SerialError&) {
      if (!vanished || Clock::now() > deadline) throw;
    }
    if (options_.stop_requested()) throw Interrupted();
    if (Clock::now() > deadline) {
      throw serial::SerialError("the board's port " + link_->describe() +
                                " vanished while connecting and did not come back within " +
                                std::to_string(options_.reconnect_timeout_ms / 1000) + " s");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

void Turntable::claim_session() {
  std::random_device device;
  uint16_t id = session_;
  while (id == session_)
    id = static_cast<uint16_t>(std::uniform_int_distribution<int>(1, 65535)(device));
  try {
    send("SESSION id=" + std::to_string(id));
    session_ = id;
  } catch (const board::BoardError& e) {
    if (e.code() != 5) throw;
    session_ = 0;
    spdlog::warn(
        "the firmware has no SESSION command: a reset whose @boot is lost goes unnoticed; "
        "flash the current firmware");
  }
}

void Turntable::forget_session() noexcept {
  try {
    claim_session();
    spdlog::info("the angle frame is no longer trusted: board session now {}", session_);
  } catch (const std::exception& e) {
    spdlog::warn("marking the angle frame as lost: {}", e.what());
  }
}

bool Turntable::session_lost(const std::optional<board::BoardLine>& reply) {
  if (session_ == 0) return false;
  const board::BoardLine answer = reply ? *reply : send("SESSION");
  if (!answer.has("session")) return false;
  const bool lost = answer.get_int("session") != session_;
  if (lost)
    spdlog::warn("the board forgot session {} ({}): it restarted unannounced", session_,
                 answer.raw);
  return lost;
}

// Opens the link, waits for the banner (opening a UNO resets it), then asks INFO and checks the
// protocol version. True when the board booted, i.e. lost its position.
bool Turntable::open_client() {
  board::ClientOptions client_options = options_.client;
  if (client_) {
    retransmissions_before_ += client_->retransmissions();
    client_options.first_seq = static_cast<uint16_t>(client_->last_seq() + 101);
  }
  client_.reset();
  serial::ByteStream& stream = link_->open();
  client_ = std::make_unique<board::BoardClient>(stream, client_options);
  client_->on_damaged_line([](const std::string& raw) {
    spdlog::debug("damaged line from the board: {}", util::printable(raw));  // any bytes
  });
  bool booted = false;
  try {
    client_->wait_event("@boot", std::nullopt, options_.boot_timeout_ms);
    booted = true;
  } catch (const board::ProtocolError&) {
    spdlog::debug("no @boot banner from {}: the board was already running", link_->describe());
    booted = session_lost();  // or its banner was lost
  }
  const board::BoardLine info = send("INFO");
  if (info.get_int("proto") != proto::kProtocolVersion) {
    throw board::ProtocolError(
        "the board on " + link_->describe() + " speaks protocol v" + info.get("proto") +
        " but scanhost speaks v" + std::to_string(proto::kProtocolVersion) +
        ": flash the matching firmware with `cmake --build build --target flash` (configure "
        "with -DFLASH_PORT=" +
        link_->describe() + ")");
  }
  identity_ =
      "fw=" + (info.has("fw") ? info.get("fw") : std::string("?")) + " proto=" + info.get("proto");
  return booted;
}

void Turntable::reconnect() {
  ++reconnects_;
  spdlog::warn("the board's port {} vanished: waiting for it to come back", link_->describe());
  const auto deadline = Clock::now() + std::chrono::milliseconds(options_.reconnect_timeout_ms);
  for (;;) {
    if (options_.stop_requested()) throw Interrupted();
    try {
      if (open_client()) after_reset();
      break;
    } catch (const serial::SerialError& e) {
      if (Clock::now() > deadline) {
        throw serial::SerialError(std::string(e.what()) + " (and it did not come back within " +
                                  std::to_string(options_.reconnect_timeout_ms / 1000) + " s)");
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  const board::BoardLine status = send("STATUS");
  spdlog::info("reconnected to {} ({}): {}", link_->describe(), identity_, status.raw);
}

// The firmware restarted and its position is lost: home again before any further move.
void Turntable::after_reset() {
  ++resets_;
  spdlog::warn("the board restarted (firmware reset): homing again");
  while (client_->next_event(0)) {
  }  // the banner (when it came) and whatever the old life left queued
  if (!home_asked_) {
    spdlog::warn(
        "the scan did not start at the home switch (--home): the angles after this reset "
        "count from the switch, not from the first shot");
  }
  try {
    calm_fresh_board();
    home();
  } catch (const board::BoardError& e) {
    throw board::ProtocolError(std::string("the board restarted and lost its position, and homing "
                                           "failed: ") +
                               e.what() + "; home it by hand, then --resume");
  }
}

void Turntable::calm_fresh_board() {
  claim_session();  // first: a further reset while homing is caught too
  send("STOP");  // a retransmitted MOVE may have started on the fresh board: HOME is refused then
  wait_idle();
}

// A line damaged where its checksum marker was arrives unchecked (the checksum is optional) and
// is refused as malformed: the host's own commands are well formed, so such a refusal is retried
// with a new sequence number.
board::BoardLine Turntable::send(const std::string& text) {
  for (int attempt = 0;; ++attempt) {
    try {
      return client_->command(text);
    } catch (const board::BoardError& e) {
      const int c = e.code();
      const bool damage_like = c == 3 || c == 4 || c == 5 || c == 7 || c == 8;
      if (!damage_like || attempt >= 2) throw;
      spdlog::warn("{}: sending it again", e.what());
    }
  }
}

board::BoardLine Turntable::command(const std::string& text) {
  for (int attempt = 0;; ++attempt) {
    try {
      return send(text);
    } catch (const serial::PortVanished&) {
      if (attempt >= 2) throw;
      reconnect();
    } catch (const board::BoardError& e) {
      if (e.code() != static_cast<int>(proto::Error::kAlarmLocked)) throw;
      throw AlarmLatched(latched_alarm());
    }
  }
}

std::string Turntable::latched_alarm() {
  try {
    const board::BoardLine status = send("STATUS");
    return status.has("alarm") ? status.get("alarm") : "";
  } catch (const std::exception&) {
    return "";  // the refusal said enough
  }
}

bool Turntable::resume_unasked_hold(const board::BoardLine& status) {
  if (!status.has("state") || status.get("state") != "hold") return false;
  spdlog::warn(
      "the board paused the motion in a feed hold nobody asked for (a damaged byte?): "
      "resuming it");
  client_->realtime(proto::kRealtimeResume);
  return true;
}

// A `@done` can be lost on a noisy line: after status_poll_ms of silence STATUS is asked, and an
// idle board at the end of the move counts as done.
board::BoardLine Turntable::wait_done(uint16_t seq, std::optional<double> target) {
  const auto deadline = Clock::now() + std::chrono::milliseconds(options_.move_timeout_ms);
  const auto poll_every = std::chrono::milliseconds(options_.status_poll_ms);
  auto next_poll = Clock::now() + poll_every;
  std::optional<board::BoardLine> idle;
  while (Clock::now() < deadline) {
    if (options_.stop_requested()) throw Interrupted();
    std::optional<board::BoardLine> event = client_->next_event(idle ? 0 : 50);
    if (event && event->word == "@done" && event->seq == seq) {
      // A `@done` sent just before a reset can arrive ahead of the banner: anything already
      // queued behind it is looked at before the move counts as done.
      while (std::optional<board::BoardLine> later = client_->next_event(0)) {
        if (later->word == "@boot") throw FirmwareReset{};
      }
      return *event;
    }
    if (event && event->word == "@boot") throw FirmwareReset{};
    if (event && event->word == "@alarm")
      throw AlarmLatched(event->has("msg") ? event->get("msg") : "");
    if (event) continue;
    if (idle) {  // nothing else queued behind the STATUS reply
      spdlog::warn("no @done N{} from the board (lost on the line?); STATUS: {}", seq, idle->raw);
      return *idle;
    }
    if (Clock::now() < next_poll) continue;
    next_poll = Clock::now() + poll_every;
    board::BoardLine status = send("STATUS");
    if (resume_unasked_hold(status)) continue;
    const bool at_rest = status.has("state") && status.get("state") == "idle";
    if (at_rest && session_lost()) throw FirmwareReset{};  // a reset cancels the move: idle
    if (at_rest && status.has("deg") &&
        (!target || std::fabs(status.get_milli("deg") - *target) <= options_.tolerance_deg)) {
      idle = status;
    }
  }
  throw board::ProtocolError("no @done N" + std::to_string(seq) + " from the board within " +
                             std::to_string(options_.move_timeout_ms) + " ms");
}

// Each failure is recovered at the start of the next try, inside it, so that the port vanishing
// or the board restarting during a recovery (re-homing, reconnecting) is recovered in turn.
double Turntable::move_to(double deg) {
  enum class Recovery { kNone, kRehome, kReconnect } pending = Recovery::kNone;
  std::string last_problem;
  for (int attempt = 0; attempt < 6; ++attempt) {
    try {
      if (pending == Recovery::kReconnect) reconnect();
      if (pending == Recovery::kRehome) after_reset();
      pending = Recovery::kNone;
      const board::BoardLine accepted = command("MOVE deg=" + milli(deg));
      if (session_lost(accepted)) throw FirmwareReset{};  // moving in a frame the reset lost
      const board::BoardLine done = wait_done(client_->last_seq(), deg);
      const double reported = done.get_milli("deg");
      if (std::fabs(reported - deg) <= options_.tolerance_deg) return reported;
      last_problem = "it reported " + milli(reported) + "°";
      spdlog::warn("MOVE to {}°: {}; moving again", milli(deg), last_problem);
    } catch (const FirmwareReset&) {
      last_problem = "the board restarted";
      pending = Recovery::kRehome;
    } catch (const serial::PortVanished&) {
      last_problem = "the port vanished";
      pending = Recovery::kReconnect;
    } catch (const board::BoardError& e) {
      // The protocol's answer to `busy`: send it again once the motion has ended.
      if (e.code() != static_cast<int>(proto::Error::kBusy)) throw;
      last_problem = "its motion queue was full";
      spdlog::warn("{}: the board's motion queue is full; waiting for it to finish", e.what());
      wait_idle();
    }
  }
  throw board::ProtocolError("the turntable did not reach " + milli(deg) + "° (" + last_problem +
                             ")");
}

void Turntable::home() {
  home_asked_ = true;  // a reset cutting this homing short still means the scan homed first
  bool restarted = false;
  for (int attempt = 0;; ++attempt) {
    try {
      if (restarted) calm_fresh_board();  // inside the try: the port may vanish meanwhile
      restarted = false;
      command("HOME");
      wait_done(client_->last_seq(), std::nullopt);
      return;
    } catch (const FirmwareReset&) {  // homing again finds the switch as well as the first time
      if (attempt >= 2) throw board::ProtocolError("the board restarted while homing (3rd try)");
      ++resets_;
      spdlog::warn("the board restarted while homing: homing again");
      restarted = true;
    } catch (const serial::PortVanished&) {
      if (attempt >= 2) throw;
      const int resets_before = resets_;
      reconnect();
      if (resets_ != resets_before) return;  // the reconnect found a fresh board and homed it
    }
  }
}

void Turntable::wait_idle() {
  const auto deadline = Clock::now() + std::chrono::milliseconds(options_.move_timeout_ms);
  while (Clock::now() < deadline) {
    const board::BoardLine status = send("STATUS");
    if (!status.has("state") || status.get("state") == "idle" || status.get("state") == "alarm")
      return;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

void Turntable::spin(double rpm) {
  command("SPIN rpm=" + milli(rpm));
}

std::optional<double> Turntable::next_position(int timeout_ms) {
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  const auto quiet_limit = std::chrono::milliseconds(options_.status_poll_ms);
  auto last_heard = Clock::now();
  while (Clock::now() < deadline) {
    if (options_.stop_requested()) throw Interrupted();
    std::optional<board::BoardLine> event = client_->next_event(20);
    if (!event) {
      if (Clock::now() - last_heard < quiet_limit) continue;
      last_heard = Clock::now();  // a held board sends no `@pos`: ask what it is doing
      resume_unasked_hold(send("STATUS"));
      continue;
    }
    last_heard = Clock::now();
    if (event->word == "@pos" && event->has("deg")) return event->get_milli("deg");
    if (event->word == "@boot") {
      throw board::ProtocolError("the board restarted during a continuous scan: --resume it");
    }
    if (event->word == "@alarm") throw AlarmLatched(event->has("msg") ? event->get("msg") : "");
  }
  return std::nullopt;
}

void Turntable::stop() noexcept {
  if (!client_) return;
  try {
    send("STOP");
    wait_idle();  // the firmware refuses OUT while it decelerates
    send("OUT off");
    spdlog::info("motor stopped, outputs off");
  } catch (const std::exception& e) {
    spdlog::warn("stopping the turntable: {}", e.what());
  }
}

}  // namespace capture
