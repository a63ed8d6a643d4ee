#include "fake_turntable.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <thread>
#include <utility>

#include "protocol/fixed.h"
#include "scanfolder/scan_writer.h"

namespace fakes {
namespace {

std::string field_text(const proto::Field* field) {
  return field && field->value ? std::string(field->value, field->value_len) : std::string();
}

std::string milli(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", value);
  return text;
}

class FakeLink : public capture::Link {
 public:
  explicit FakeLink(FakeTurntable& board) : board_(board) {}
  serial::ByteStream& open() override {
    if (opened_ && !board_.reopen()) throw serial::SerialError("fake port is absent");
    opened_ = true;
    return board_;
  }
  std::string describe() const override { return "fake"; }

 private:
  FakeTurntable& board_;
  bool opened_ = false;
};

}  // namespace

std::unique_ptr<capture::Link> fake_link(FakeTurntable& board) {
  return std::make_unique<FakeLink>(board);
}

FakeTurntable::FakeTurntable() : random_(seed), start_(Clock::now()) {
  boot();
}

void FakeTurntable::boot(bool banner) {
  offset_ = true_angle();  // the firmware counts from where the platter happens to be
  from_ = to_ = offset_;
  held_ = false;
  move_end_ = 0;
  spin_deg_s_ = 0;
  done_seq_.reset();
  last_seq_.reset();
  reader_.reset();
  session_ = 0;
  if (banner) emit("@boot", std::nullopt, "proto=1 fw=fake-1.0");
}

double FakeTurntable::true_angle() {
  const double t = std::chrono::duration<double>(Clock::now() - start_).count();
  if (spin_deg_s_ != 0) return spin_from_ + spin_deg_s_ * (t - spin_since_);
  if (held_) return from_;
  if (t >= move_end_ || move_end_ <= move_start_) return to_;
  return from_ + (to_ - from_) * (t - move_start_) / (move_end_ - move_start_);
}

void FakeTurntable::advance() {
  const double t = std::chrono::duration<double>(Clock::now() - start_).count();
  if (done_seq_ && !held_ && t >= move_end_ + settle_ms / 1000.0) {
    emit("@done", done_seq_, "pos=0 deg=" + milli(reported(to_)));
    done_seq_.reset();
  }
  while (spin_deg_s_ != 0 && t >= next_pos_) {
    emit("@pos", std::nullopt,
         "deg=" + milli(reported(spin_from_ + spin_deg_s_ * (next_pos_ - spin_since_))));
    next_pos_ += pos_every_ms / 1000.0;
  }
}

void FakeTurntable::emit(const std::string& word, std::optional<uint16_t> seq,
                         const std::string& fields) {
  char buffer[proto::kMaxBoardLine];
  proto::LineWriter writer(buffer, sizeof buffer);
  writer.word(proto::FlashStr::of(word.c_str()));
  if (seq) writer.seq(*seq);
  if (!fields.empty()) writer.raw(fields.data(), static_cast<uint8_t>(fields.size()));
  const std::string line(buffer, writer.finish());
  if ((word == "ok" || word == "err") && seq) last_reply_ = line;  // kept for retransmissions
  for (char c : line) {
    const double roll = std::uniform_real_distribution<double>(0, 1)(random_);
    if (roll < byte_fault_rate / 2) continue;
    output_ += roll < byte_fault_rate ? static_cast<char>(c ^ 0x10) : c;
  }
}

void FakeTurntable::reply(const std::string& word, const proto::Line& line,
                          const std::string& fields) {
  emit(word, line.has_seq ? std::optional<uint16_t>(line.seq) : std::nullopt, fields);
}

void FakeTurntable::write(const std::string& bytes) {
  if (vanished_) throw serial::PortVanished("fake port is gone");
  for (char c : bytes) {
    const double roll = std::uniform_real_distribution<double>(0, 1)(random_);
    if (roll < byte_fault_rate / 2) continue;
    if (roll < byte_fault_rate) c = static_cast<char>(c ^ 0x10);
    if (c == proto::kRealtimeResume) {  // cycle start: a held move begins now
      ++resumes_;
      const double now = std::chrono::duration<double>(Clock::now() - start_).count();
      if (held_ && held_spin_deg_s_ != 0) {
        spin_from_ = from_;
        spin_since_ = next_pos_ = now;
        spin_deg_s_ = held_spin_deg_s_;
      } else if (held_) {
        move_start_ = now;
        move_end_ = move_start_ + held_duration_;
      }
      held_ = false;
      continue;
    }
    switch (reader_.feed(c)) {
      case proto::FeedResult::kPending:
        break;
      case proto::FeedResult::kError:
        emit("err", std::nullopt, "code=2 msg=bad_line");
        break;
      case proto::FeedResult::kLine: {
        const proto::Line& line = reader_.line();
        if (commands_++ == reset_at_command) {
          boot(!quiet_reset);
          break;
        }
        if (commands_ - 1 == vanish_at_command) {
          vanished_ = true;
          output_.clear();
          throw serial::PortVanished("fake port is gone");
        }
        if (line.has_seq && last_seq_ == line.seq) {  // a retransmission: the stored reply again
          output_ += last_reply_;
          break;
        }
        last_seq_ = line.has_seq ? std::optional<uint16_t>(line.seq) : std::nullopt;
        execute(line);
      }
    }
  }
}

void FakeTurntable::press_estop() {
  const double t = std::chrono::duration<double>(Clock::now() - start_).count();
  from_ = to_ = true_angle();
  spin_deg_s_ = 0;
  move_end_ = t;
  done_seq_.reset();
  alarm_ = "estop";
  emit("@alarm", std::nullopt, "code=1 msg=estop");
}

void FakeTurntable::execute(const proto::Line& line) {
  const double t = std::chrono::duration<double>(Clock::now() - start_).count();
  const std::string verb(line.word, line.word_len);
  if (verb == "INFO") return reply("ok", line, "proto=1 fw=fake-1.0");
  if (verb == "STATUS") {
    const bool busy =
        spin_deg_s_ != 0 || (done_seq_ && t < move_end_ + settle_ms / 1000.0) || t < move_end_;
    const char* state = !alarm_.empty() ? "alarm" : held_ ? "hold" : busy ? "moving" : "idle";
    return reply("ok", line,
                 std::string("state=") + state + " deg=" + milli(reported(true_angle())) +
                     " alarm=" + (alarm_.empty() ? "none" : alarm_));
  }
  if (verb == "CLEAR") {
    if (estop_held) return reply("err", line, "code=11 msg=alarm_locked");
    alarm_.clear();
    return reply("ok", line, "");
  }
  if (!alarm_.empty() && (verb == "MOVE" || verb == "HOME" || verb == "SPIN")) {
    return reply("err", line, "code=11 msg=alarm_locked");
  }
  if (verb == "MOVE" || verb == "HOME") {
    if (spin_deg_s_ != 0) return reply("err", line, "code=12 msg=wrong_state");
    if (commands_ - 1 == busy_at_command) return reply("err", line, "code=10 msg=busy");
    if (verb == "HOME" && !has_home_switch) return reply("err", line, "code=14 msg=not_supported");
    const proto::Field* deg = line.find(PROTO_STR("deg"));
    int32_t mdeg = 0;
    if (verb == "MOVE" &&
        (!deg || !deg->value || !proto::parse_milli(deg->value, deg->value_len, &mdeg))) {
      return reply("err", line, "code=8 msg=bad_value");  // as strict as the firmware
    }
    double target = mdeg / 1000.0 + offset_;
    if (verb == "HOME") target = offset_ = 0;  // the switch is at physical 0
    from_ = true_angle();
    to_ = target;
    move_start_ = t;
    const double distance = std::fabs(to_ - from_);
    double duration = distance / speed_deg_s;
    if (accel_deg_s2 > 0) {  // triangle when it never reaches full speed, else trapezoid
      const double ramp = speed_deg_s * speed_deg_s / accel_deg_s2;
      duration = distance < ramp ? 2 * std::sqrt(distance / accel_deg_s2)
                                 : distance / speed_deg_s + speed_deg_s / accel_deg_s2;
    }
    move_end_ = t + duration;
    held_ = verb == "MOVE" && commands_ - 1 == hold_at_command;
    held_duration_ = duration;
    held_spin_deg_s_ = 0;
    motion_seconds_ += duration + settle_ms / 1000.0;
    done_seq_ = line.seq;
    reply("ok", line, verb == "MOVE" ? "session=" + std::to_string(session_) : "");
    if (moves_++ == estop_at_move) press_estop();
    return;
  }
  if (verb == "SPIN") {
    spin_from_ = from_ = to_ = true_angle();
    spin_since_ = next_pos_ = t;
    spin_deg_s_ = 6 * std::strtod(field_text(line.find(PROTO_STR("rpm"))).c_str(), nullptr);
    held_spin_deg_s_ = 0;
    if (commands_ - 1 == hold_at_command) {  // no `@pos` and no turning until `~`
      held_ = true;
      std::swap(held_spin_deg_s_, spin_deg_s_);
    }
    return reply("ok", line, "");
  }
  if (verb == "STOP") {
    from_ = to_ = true_angle();
    held_ = false;
    spin_deg_s_ = 0;
    move_end_ = t;
    return reply("ok", line, "");
  }
  if (verb == "SESSION") {
    const proto::Field* id = line.find(PROTO_STR("id"));
    if (id) session_ = std::atoi(field_text(id).c_str());
    return reply("ok", line, "session=" + std::to_string(session_));
  }
  if (verb == "OUT" || verb == "GET" || verb == "SET") return reply("ok", line, "settle_ms=2");
  reply("err", line, "code=5 msg=unknown_command");
}

std::string FakeTurntable::read(size_t max, int timeout_ms) {
  if (vanished_) throw serial::PortVanished("fake port is gone");
  advance();
  if (output_.empty()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(std::min(timeout_ms, 1)));
    advance();
  }
  const std::string chunk = output_.substr(0, max);
  output_.erase(0, chunk.size());
  return chunk;
}

bool FakeTurntable::reopen() {
  if (!vanished_) return true;
  if (failed_opens_++ < vanished_opens) return false;
  vanished_ = false;
  boot();  // opening a UNO's port resets it
  return true;
}

std::vector<uint8_t> platter_image(double angle_deg, int blur, double gain) {
  cv::Mat image(150, 200, CV_8UC1, cv::Scalar(110));
  std::mt19937 layout(42);
  const double a = angle_deg * CV_PI / 180;
  for (int i = 0; i < 80; ++i) {
    const double r = std::uniform_real_distribution<double>(5, 70)(layout);
    const double phi = std::uniform_real_distribution<double>(0, 2 * CV_PI)(layout);
    const int level = std::uniform_int_distribution<int>(30, 220)(layout);
    const int size = std::uniform_int_distribution<int>(2, 6)(layout);
    const cv::Point2d centre(100 + r * std::cos(phi + a), 75 + 0.5 * r * std::sin(phi + a));
    cv::circle(image, centre * 16, size * 16, cv::Scalar(level), cv::FILLED, cv::LINE_AA, 4);
  }
  if (blur > 0) cv::GaussianBlur(image, image, cv::Size(0, 0), blur);
  if (gain != 1.0) image.convertTo(image, -1, gain);
  std::vector<uint8_t> jpeg;
  cv::imencode(".jpg", image, jpeg, {cv::IMWRITE_JPEG_QUALITY, 92});
  return jpeg;
}

FakeCamera::FakeCamera(FakeTurntable& board, CameraFaults faults, unsigned seed)
    : board_(board), faults_(faults), random_(seed) {}

camera::Frame FakeCamera::capture() {
  ++captures_;
  if (faults_.never_answers) throw camera::CameraError("fake camera: no answer within 15000 ms");
  const double angle = board_.true_angle();
  if (exposure_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(exposure_ms));
  const double roll = std::uniform_real_distribution<double>(0, 1)(random_);
  double edge = faults_.fail_rate;
  if (roll < edge) throw camera::CameraError("fake camera: capture failed");
  camera::Frame frame;
  const bool blurred = roll < (edge += faults_.blur_rate);
  const bool dark = !blurred && roll < (edge += faults_.dark_rate);
  frame.encoded = platter_image(angle, blurred ? 6 : 0, dark ? 0.05 : 1.0);
  if (!blurred && !dark && roll < edge + faults_.corrupt_rate)
    frame.encoded.resize(frame.encoded.size() / 2);
  true_angles_[scanfolder::sha256_hex(frame.encoded.data(), frame.encoded.size())] = angle;
  return frame;
}

}  // namespace fakes
