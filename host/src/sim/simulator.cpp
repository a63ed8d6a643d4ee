#include "sim/simulator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "sim/simulator_chip.h"
#include "sim/simulator_pty.h"

namespace sim {
namespace {

constexpr uint64_t kSliceCycles = kCpuHz / 2000;  // 0.5 ms: the history's resolution

double seconds_of(uint64_t cycle) {
  return static_cast<double>(cycle) / kCpuHz;
}

}  // namespace

Simulator::Simulator(const SimOptions& options)
    : options_(options),
      history_(options.speedup),
      to_board_(options.serial, options.seed * 2 + 1),
      from_board_(options.serial, options.seed * 2 + 2) {
  if (!(options.speedup > 0 && options.speedup <= 1000)) {
    throw std::invalid_argument("the speed-up factor must be above 0 and at most 1000");
  }
  if (options.unplug_for_s < 0)
    throw std::invalid_argument("the unplug duration must not be negative");
  options_.mechanical.seed = options.seed * 2 + 3;
  std::sort(options_.unplug_at_s.begin(), options_.unplug_at_s.end());
  std::sort(options_.reset_at_s.begin(), options_.reset_at_s.end());
  std::sort(options_.estop_at_s.begin(), options_.estop_at_s.end());
  platter_ = std::make_unique<Platter>(options_.profile, options_.platter, options_.mechanical);
  pty_ = std::make_unique<PtyMaster>(options_.link);
  chip_ = options_.firmware_elf.empty() ? make_host_core_chip(*platter_)
                                        : make_avr_chip(options_.firmware_elf, *platter_);
  chip_->set_pot(options_.pot);
  load_eeprom();
  history_.record(0, platter_->platter_deg());
  if (options_.camera.enabled) {
    const SimCameraOptions& c = options_.camera;
    camera_ = std::make_unique<VirtualCamera>(
        build_scene(c.scene), make_camera(options_.profile, c.settings), c.settings, history_);
    CameraServerOptions server = c.server;
    server.width = camera_->camera().width;
    server.height = camera_->camera().height;
    VirtualCamera* camera = camera_.get();
    server_ = std::make_unique<CameraServer>(server, [camera] { return camera->capture(); });
  }
}

Simulator::~Simulator() {
  server_.reset();  // while the loop still runs: a capture in progress waits for its clock
  stop();
}

void Simulator::start() {
  if (thread_.joinable()) return;
  running_ = true;
  thread_ = std::thread([this] { loop(nullptr); });
}

void Simulator::stop() {
  running_ = false;
  if (thread_.joinable() && thread_.get_id() != std::this_thread::get_id()) thread_.join();
  std::lock_guard<std::mutex> lock(mutex_);
  save_eeprom_locked();
}

void Simulator::run(const std::atomic<bool>* keep_running) {
  running_ = true;
  loop(keep_running);
}

// Wall-locked loop: runs slices while simulated time is behind wall time × speed-up, and waits
// for the client's bytes (or the next slice) when it is ahead. It never sets running_ itself: a
// stop() that comes before the thread has begun must end it (a SIGTERM right after start-up
// once made scanhost sim's thread run on, and its exit hang in join()).
void Simulator::loop(const std::atomic<bool>* keep_running) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point wall_start = Clock::now();
  const uint64_t cycle_start = cycle_;
  auto go_on = [&] { return running_ && (keep_running == nullptr || *keep_running); };
  Clock::time_point next_save = wall_start;
  while (go_on()) {
    if (Clock::now() >= next_save) {
      next_save = Clock::now() + std::chrono::milliseconds(200);
      std::lock_guard<std::mutex> lock(mutex_);
      save_eeprom_locked();
    }
    const double wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
    const uint64_t due = cycle_start + static_cast<uint64_t>(wall_s * options_.speedup * kCpuHz);
    if (cycle_ >= due) {
      const double ahead_wall_s = seconds_of(cycle_ + kSliceCycles - due) / options_.speedup;
      const int wait_ms = static_cast<int>(std::clamp(std::ceil(ahead_wall_s * 1000), 1.0, 20.0));
      pty_->wait_readable(wait_ms);
      continue;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    slice(std::min(due, cycle_ + kSliceCycles));
  }
}

// One slice: a new client resets the chip (DTR), the client's bytes in, faults due, the chip
// and platter to `end`, bytes out.
void Simulator::slice(uint64_t end) {
  if (pty_->poll_client()) {
    ++connections_;
    if (options_.reset_on_open) {
      ++uncounted_resets_;
      chip_->reset();
    }
  }
  std::string in;
  for (char c : pty_->read_available()) to_board_.pass(static_cast<uint8_t>(c), in);
  for (char c : in) chip_->receive(static_cast<uint8_t>(c));
  scheduled_faults(seconds_of(cycle_));
  chip_->run_to(end);
  cycle_ = end;
  history_.record(seconds_of(end), platter_->platter_deg());
  pump_output(end);
}

void Simulator::scheduled_faults(double t) {
  if (replug_at_s_ >= 0 && t >= replug_at_s_) {
    replug_at_s_ = -1;
    pty_->plug();
  }
  while (next_unplug_ < options_.unplug_at_s.size() && t >= options_.unplug_at_s[next_unplug_]) {
    ++next_unplug_;
    unplug_locked(options_.unplug_for_s);
  }
  if (estop_release_at_s_ >= 0 && t >= estop_release_at_s_) {
    estop_release_at_s_ = -1;
    estop_ = false;
    chip_->set_estop(false);
  }
  while (next_estop_ < options_.estop_at_s.size() && t >= options_.estop_at_s[next_estop_]) {
    ++next_estop_;
    estop_ = true;
    chip_->set_estop(true);
    estop_release_at_s_ = options_.estop_for_s < 0 ? -1 : t + options_.estop_for_s;
  }
  while (next_reset_ < options_.reset_at_s.size() && t >= options_.reset_at_s[next_reset_]) {
    ++next_reset_;
    chip_->reset();
  }
  if (options_.reset_after_steps >= 0 && !step_reset_done_ &&
      std::abs(platter_->commanded_steps()) >= options_.reset_after_steps) {
    step_reset_done_ = true;
    chip_->reset();
  }
}

void Simulator::unplug_locked(double seconds) {
  if (!pty_->plugged()) return;
  pty_->unplug();
  ++unplugs_;
  replug_at_s_ = seconds_of(cycle_) + seconds;
}

// Hands the chip's bytes whose time has come to the client, through the faulty wire; with no
// client they go nowhere.
void Simulator::pump_output(uint64_t end) {
  std::deque<TimedByte>& tx = chip_->transmitted();
  std::string out;
  while (!tx.empty() && tx.front().cycle <= end) {
    if (pty_->has_client()) {
      from_board_.pass(tx.front().byte, out);
    } else {
      ++unread_lost_;
    }
    tx.pop_front();
  }
  if (!out.empty()) unread_lost_ += pty_->write(out);
}

std::string Simulator::device() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return pty_->device();
}

SimStats Simulator::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  SimStats s;
  s.time_s = seconds_of(cycle_);
  s.platter_deg = platter_->platter_deg();
  s.commanded_steps = platter_->commanded_steps();
  s.lost_steps = platter_->lost_steps();
  s.injected_lost_steps = platter_->injected_lost_steps();
  s.stalled = platter_->stalled();
  s.home = platter_->home_active();
  s.encoder = platter_->encoder_count();
  s.resets = chip_->resets() - uncounted_resets_;
  s.connections = connections_;
  s.estop = estop_;
  s.unplugs = unplugs_;
  s.plugged = pty_->plugged();
  s.device = pty_->device();
  s.to_board = to_board_.counts();
  s.from_board = from_board_.counts();
  s.unread_bytes_lost = unread_lost_;
  return s;
}

uint16_t Simulator::camera_port() const {
  return server_ ? server_->port() : 0;
}

CameraServerCounts Simulator::camera_counts() const {
  return server_ ? server_->counts() : CameraServerCounts{};
}

void Simulator::unplug_for(double seconds) {
  std::lock_guard<std::mutex> lock(mutex_);
  unplug_locked(seconds);
}

void Simulator::reset_chip() {
  std::lock_guard<std::mutex> lock(mutex_);
  chip_->reset();
}

void Simulator::set_pot(uint16_t value) {
  std::lock_guard<std::mutex> lock(mutex_);
  chip_->set_pot(value);
}

void Simulator::set_estop(bool pressed) {
  std::lock_guard<std::mutex> lock(mutex_);
  estop_ = pressed;
  estop_release_at_s_ = -1;
  chip_->set_estop(pressed);
}

// The image from the file, then a reset so that the firmware starts on it; a new file is
// written at once, so that a path that cannot be written fails here and not at exit.
void Simulator::load_eeprom() {
  saved_eeprom_ = chip_->eeprom();
  const std::string& path = options_.eeprom_file;
  if (path.empty()) return;
  if (!std::filesystem::exists(path)) {
    saved_eeprom_.clear();
    save_eeprom_locked();
    if (saved_eeprom_.empty()) throw std::runtime_error("cannot write the EEPROM image " + path);
    return;
  }
  std::ifstream in(path, std::ios::binary);
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                             std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) throw std::runtime_error("cannot read the EEPROM image " + path);
  if (bytes.size() != kEepromBytes) {
    throw std::runtime_error("the EEPROM image " + path + " has " + std::to_string(bytes.size()) +
                             " bytes, not " + std::to_string(kEepromBytes));
  }
  chip_->load_eeprom(bytes);
  ++uncounted_resets_;
  chip_->reset();
  saved_eeprom_ = bytes;
}

// Writes the image when it changed since the last write: a new file renamed over the old one,
// so that a crash never leaves half an image.
void Simulator::save_eeprom_locked() {
  if (options_.eeprom_file.empty()) return;
  std::vector<uint8_t> now = chip_->eeprom();
  if (now == saved_eeprom_) return;
  const std::string temp = options_.eeprom_file + ".new";
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(now.data()), static_cast<std::streamsize>(now.size()));
    out.close();
    if (out && std::rename(temp.c_str(), options_.eeprom_file.c_str()) == 0) {
      saved_eeprom_ = std::move(now);
      return;
    }
  }
  std::remove(temp.c_str());
  if (!eeprom_error_shown_)
    std::fprintf(stderr, "scanhost sim: cannot write the EEPROM image %s\n",
                 options_.eeprom_file.c_str());
  eeprom_error_shown_ = true;
}

}  // namespace sim
