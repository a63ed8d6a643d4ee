// In-process stand-ins for the scan tests: a board that speaks the serial protocol over a
// ByteStream with a platter that really takes time to move, and a camera that photographs the
// platter's true angle at the moment it is triggered. Both inject faults on request.
#pragma once

#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "camera/camera.h"
#include "capture/turntable.h"
#include "protocol/line.h"
#include "serial/serial_port.h"

namespace fakes {

class FakeTurntable : public serial::ByteStream {
 public:
  double speed_deg_s = 3600;   // platter speed during moves
  double accel_deg_s2 = 0;     // 0: full speed at once; else trapezoidal moves
  int settle_ms = 2;           // between the end of motion and `@done`
  int pos_every_ms = 5;        // `@pos` interval while spinning
  double byte_fault_rate = 0;  // each byte either way: dropped or flipped
  int reset_at_command = -1;   // the firmware restarts when this command (0-based) arrives
  bool quiet_reset = false;    // that restart's `@boot` is lost on the line
  int vanish_at_command = -1;  // the port vanishes when this command arrives
  int vanished_opens = 3;      // opens that fail before it is back
  // A damaged byte turned into `!` right after this MOVE or SPIN (0-based command count): the
  // motion waits in a feed hold, reported by STATUS, until `~` arrives.
  int hold_at_command = -1;
  // This MOVE (0-based command count) is refused `busy` (10), as when the board's motion queue is
  // still full: the protocol says to send it again after the motion ends.
  int busy_at_command = -1;
  bool has_home_switch = true;
  // The e-stop is pressed once this MOVE or HOME (0-based) is accepted: the motion stops,
  // `@alarm code=1 msg=estop` comes instead of `@done`, motion is refused (11) until CLEAR.
  int estop_at_move = -1;
  bool estop_held = false;  // the button stays pressed: CLEAR is refused too
  unsigned seed = 1;

  FakeTurntable();
  void write(const std::string& bytes) override;
  std::string read(size_t max, int timeout_ms) override;

  // The platter's physical angle now (degrees, not wrapped).
  double true_angle();
  // Re-opening the port after a vanish: fails while it is away, then the board boots afresh.
  bool reopen();
  int commands_seen() const { return commands_; }
  int moves_executed() const { return moves_; }
  int resumes_seen() const { return resumes_; }
  // Seconds the platter spent moving and settling, summed over every move.
  double motion_seconds() const { return motion_seconds_; }

 private:
  using Clock = std::chrono::steady_clock;
  void advance();
  void execute(const proto::Line& line);
  void reply(const std::string& word, const proto::Line& line, const std::string& fields);
  void emit(const std::string& word, std::optional<uint16_t> seq, const std::string& fields);
  void boot(bool banner = true);
  void press_estop();
  double reported(double physical) const { return physical - offset_; }

  proto::LineReaderWithBuffer<proto::kMaxCommandLine> reader_;
  std::string output_;
  std::mt19937 random_;
  Clock::time_point start_;
  double from_ = 0, to_ = 0;              // physical angles of the current move
  double move_start_ = 0, move_end_ = 0;  // seconds since start_
  std::optional<uint16_t> done_seq_;
  double spin_deg_s_ = 0, spin_since_ = 0, spin_from_ = 0, next_pos_ = 0;
  double offset_ = 0;  // physical minus firmware angle: what a reset loses
  std::optional<uint16_t> last_seq_;
  int session_ = 0;    // SESSION id=, forgotten on reset
  std::string alarm_;  // the latched alarm's name, empty when none
  std::string last_reply_;
  int commands_ = 0;
  int moves_ = 0;
  double motion_seconds_ = 0;
  bool vanished_ = false;
  bool held_ = false;           // a motion accepted but paused before it started
  double held_duration_ = 0;    // how long a held move takes once resumed
  double held_spin_deg_s_ = 0;  // the speed of a held spin
  int resumes_ = 0;
  int failed_opens_ = 0;
};

// A Link over a FakeTurntable (it stays owned by the test).
std::unique_ptr<capture::Link> fake_link(FakeTurntable& board);

struct CameraFaults {
  double fail_rate = 0;     // CameraError
  double blur_rate = 0;     // heavily blurred
  double dark_rate = 0;     // underexposed
  double corrupt_rate = 0;  // truncated JPEG
  bool never_answers = false;
};

// Photographs a textured disc turned by the platter's true angle; remembers that angle for every
// image it delivered, by the image's SHA-256.
class FakeCamera : public camera::Camera {
 public:
  FakeCamera(FakeTurntable& board, CameraFaults faults = {}, unsigned seed = 2);
  std::string describe() const override { return "fake camera"; }
  camera::Frame capture() override;
  // Every delivered image's true angle, by checksum.
  const std::map<std::string, double>& true_angles() const { return true_angles_; }
  int captures() const { return captures_; }
  int exposure_ms = 0;  // sleeps this long per capture (benchmark)

 private:
  FakeTurntable& board_;
  CameraFaults faults_;
  std::mt19937 random_;
  std::map<std::string, double> true_angles_;
  int captures_ = 0;
};

// The test image of the platter at `angle_deg` (JPEG), deterministic.
std::vector<uint8_t> platter_image(double angle_deg, int blur = 0, double gain = 1.0);

}  // namespace fakes
