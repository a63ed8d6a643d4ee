#include "sim/simulator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "sim/simulator_chip.h"
#include "sim/simulator_pty.h"

namespace sim {
namespace {

constexpr uint64_t kSliceCycles = kCpuHz / 2000;  // 0.5 ms: the history's resolution

double seconds_of(uint64_t cycle) { return static_cast<double>(cycle) / kCpuHz; }

}  // namespace

Simulator::Simulator(const SimOptions& options)
    : options_(options),
      history_(options.speedup),
      to_board_(options.serial, options.seed * 2 + 1),
      from_board_(options.serial, options.seed * 2 + 2) {
  if (!(options.speedup > 0 && options.speedup <= 1000)) {
    throw std::invalid_argument("the speed-up factor must be above 0 and at most 1000");
  }
  if (options.unplug_for_s < 0) throw std::invalid_argument("the unplug duration must not be negative");
  options_.mechanical.seed = options.seed * 2 + 3;
  std::sort(options_.unplug_at_s.begin(), options_.unplug_at_s.end());
  std::sort(options_.reset_at_s.begin(), options_.reset_at_s.end());
  platter_ = std::make_unique<Platter>(options_.profile, options_.platter, options_.mechanical);
  pty_ = std::make_unique<PtyMaster>(options_.link);
  chip_ = options_.firmware_elf.empty() ? make_host_core_chip(*platter_)
                                        : make_avr_chip(options_.firmware_elf, *platter_);
  chip_->set_pot(options_.pot);
  history_.record(0, platter_->platter_deg());
  if (options_.camera.enabled) {
    const SimCameraOptions& c = options_.camera;
    camera_ = std::make_unique<VirtualCamera>(build_scene(c.scene), make_camera(options_.profile, c.settings),
                                              c.settings, history_);
    CameraServerOptions server = c.server;
    server.width = c.settings.width;
    server.height = c.settings.height;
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
  thread_ = std::thread([this] { run(); });
}

void Simulator::stop() {
  running_ = false;
  if (thread_.joinable() && thread_.get_id() != std::this_thread::get_id()) thread_.join();
}

// Wall-locked loop: runs slices while simulated time is behind wall time × speed-up, and waits
// for the client's bytes (or the next slice) when it is ahead.
void Simulator::run(const std::atomic<bool>* keep_running) {
  running_ = true;
  using Clock = std::chrono::steady_clock;
  const Clock::time_point wall_start = Clock::now();
  const uint64_t cycle_start = cycle_;
  auto go_on = [&] { return running_ && (keep_running == nullptr || *keep_running); };
  while (go_on()) {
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

// One slice: the client's bytes in, faults due, the chip and platter to `end`, bytes out.
void Simulator::slice(uint64_t end) {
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

// Hands the chip's bytes whose time has come to the client, through the faulty wire.
void Simulator::pump_output(uint64_t end) {
  std::deque<TimedByte>& tx = chip_->transmitted();
  std::string out;
  while (!tx.empty() && tx.front().cycle <= end) {
    from_board_.pass(tx.front().byte, out);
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
  s.resets = chip_->resets();
  s.unplugs = unplugs_;
  s.plugged = pty_->plugged();
  s.device = pty_->device();
  s.to_board = to_board_.counts();
  s.from_board = from_board_.counts();
  s.unread_bytes_lost = unread_lost_;
  return s;
}

uint16_t Simulator::camera_port() const { return server_ ? server_->port() : 0; }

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

}  // namespace sim
