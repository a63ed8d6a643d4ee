// The turntable as the scan sees it: absolute moves that end in the board's `@done`, spinning
// with `@pos` events, and stopping. It survives the port vanishing (reopens it and waits for the
// board) and a firmware reset (re-homes, then repeats the move), and checks each reported angle.
// A reset whose `@boot` is lost is caught by the session id the host gives the board (SESSION),
// which a reset forgets: every MOVE reply carries it, and STATUS silences and reconnects ask it.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "board/board_client.h"
#include "capture/board_alarm.h"
#include "serial/serial_port.h"
#include "util/stop_signal.h"

namespace capture {

// The user asked to stop (Ctrl-C): raised out of a wait so the scan can stop the motor.
using util::Interrupted;

// Opens the byte stream to the board, again after it vanished.
class Link {
 public:
  virtual ~Link() = default;
  // Opens (or reopens) the stream; throws serial::SerialError while the port is absent.
  virtual serial::ByteStream& open() = 0;
  virtual std::string describe() const = 0;
};

// A serial port by name (libserialport, or termios for a pseudo-terminal).
std::unique_ptr<Link> make_serial_link(const std::string& port, int baud);

struct TurntableOptions {
  int boot_timeout_ms = 3000;        // for `@boot` after opening; no banner: asked INFO instead
  int move_timeout_ms = 30000;       // MOVE or HOME to its `@done`
  int reconnect_timeout_ms = 15000;  // how long a vanished port may stay away
  double tolerance_deg = 0.2;        // reported against commanded angle
  int status_poll_ms = 1000;         // silence while moving before STATUS is asked
  board::ClientOptions client;
  std::function<bool()> stop_requested = [] { return false; };
};

class Turntable {
 public:
  Turntable(std::unique_ptr<Link> link, TurntableOptions options);

  // Opens the link and greets the board; returns its identity ("fw=... proto=..."). With
  // `continued_session` (a resumed scan's last one) a board that still holds that id keeps it:
  // it has not restarted, so its angles are the scan's (session_continued()).
  std::string connect(uint16_t continued_session = 0);
  bool session_continued() const { return session_continued_; }
  // The session id the board holds now; 0 when its firmware has none.
  uint16_t session() const { return session_; }
  // Moves to `deg` (absolute, not wrapped) and waits for `@done`; returns the reported angle.
  // Throws Interrupted, AlarmLatched, board::BoardError, board::ProtocolError,
  // serial::SerialError.
  double move_to(double deg);
  // Seeks the home switch and waits for its `@done`.
  void home();
  // Spins at `rpm` (negative: clockwise); angles then arrive as `@pos` events.
  void spin(double rpm);
  // The angle of the next `@pos` event within timeout_ms, or nullopt. After status_poll_ms
  // without one it asks STATUS, and resumes a feed hold nobody asked for.
  std::optional<double> next_position(int timeout_ms);
  // The next event of any kind within timeout_ms (e.g. GET's `@cfg` lines), or nullopt.
  std::optional<board::BoardLine> next_event(int timeout_ms) {
    return client_->next_event(timeout_ms);
  }
  // Decelerates to a stop and switches the outputs off. Never throws (it runs while unwinding).
  void stop() noexcept;
  // Gives the board a new session id, so that a resume sees the angles as lost (as after a
  // restart): an alarm stops the motor at once and steps may have been lost. Never throws.
  void forget_session() noexcept;
  // One command with the reconnect policy; returns the `ok` reply. A refusal because an alarm
  // is latched throws AlarmLatched.
  board::BoardLine command(const std::string& text);

  int reconnects() const { return reconnects_; }
  int firmware_resets() const { return resets_; }
  int retransmissions() const;
  const std::string& identity() const { return identity_; }

 private:
  // The board restarted (a `@boot` arrived): its position is lost.
  struct FirmwareReset {};

  bool open_client();
  void reconnect();
  void after_reset();
  // A new session, and the motor stopped and idle: a fresh board may run a retransmitted command.
  void calm_fresh_board();
  // Gives the board a new session id (a firmware without SESSION: the check is off, with a
  // warning).
  void claim_session();
  // True when `reply` (or, without one, the board's SESSION answer) shows another session.
  bool session_lost(const std::optional<board::BoardLine>& reply = std::nullopt);
  // The `alarm=` of STATUS ("" when it cannot be read).
  std::string latched_alarm();
  // Asks STATUS until the board is idle (or alarmed), at most move_timeout_ms.
  void wait_idle();
  // One command, a malformed-line refusal retried; no reconnect.
  board::BoardLine send(const std::string& text);
  // True (and `~` sent) when `status` shows a feed hold: the host never sends `!`, so a damaged
  // byte became one on the way.
  bool resume_unasked_hold(const board::BoardLine& status);
  // Waits for `@done` with `seq` (or, when it was lost, an idle STATUS at `target`); throws
  // FirmwareReset when `@boot` arrives first.
  board::BoardLine wait_done(uint16_t seq, std::optional<double> target);

  std::unique_ptr<Link> link_;
  TurntableOptions options_;
  std::unique_ptr<board::BoardClient> client_;
  std::string identity_;
  int reconnects_ = 0;
  int resets_ = 0;
  int retransmissions_before_ = 0;  // of clients replaced by a reconnect
  uint16_t session_ = 0;            // 0: none claimed (yet, or the firmware has no SESSION)
  bool home_asked_ = false;
  bool session_continued_ = false;  // HOME was sent: the angles are (or will be) the switch's
};

}  // namespace capture
