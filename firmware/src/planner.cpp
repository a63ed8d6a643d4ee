#include "planner.h"

#include <math.h>

#include "settings.h"
#include "stepper.h"

namespace planner {
namespace {

constexpr float kQ8CyclesPerSecond = 16000000.0f * 256.0f;

enum class Mode : uint8_t { kIdle, kMove, kSpin, kStop };

Mode mode = Mode::kIdle;
int8_t dir;          // direction of travel, +1/-1 (meaningless at rest)
int8_t spin_dir;     // wanted direction of a spin
uint32_t n;          // ramp index: steps of acceleration from rest that give the speed now
uint32_t n_cruise;   // ramp index of the cruise speed
uint32_t cruise_q8;  // cruise step interval, cycles x 256
uint32_t left;       // steps still to plan of a move
float ramp_k;        // cycles x 256 of the first step from rest: sqrt(2 / accel) seconds

// sqrt(i + 1) - sqrt(i) for the first ramp steps, whose one-step segments come fastest: a
// multiplication instead of two square roots and a division keeps the planner ahead of the ISR.
const float kFirstSteps[16] PROTO_FLASH_ATTR = {1.00000000f, 0.41421356f, 0.31783725f, 0.26794919f,
                                                0.23606798f, 0.21342177f, 0.19626157f, 0.18267581f,
                                                0.17157288f, 0.16227766f, 0.15434713f, 0.14747682f,
                                                0.14144966f, 0.13610611f, 0.13132596f, 0.12701665f};

// Interval of ramp step i -> i + 1: K * (sqrt(i + 1) - sqrt(i)), without cancellation.
float ramp_interval(uint32_t i) {
  if (i < 16) {
    float unit;
    proto::flash_read(&unit, &kFirstSteps[i], sizeof unit);
    return ramp_k * unit;
  }
  return ramp_k / (sqrtf(static_cast<float>(i + 1)) + sqrtf(static_cast<float>(i)));
}

// Longest ramp segment starting at index i: a linear interval is accurate while the count is
// a small fraction of the index (the error grows with (count / index)^2).
uint32_t ramp_limit(uint32_t i) {
  const uint32_t c = i / 8;
  return c < 1 ? 1 : (c > 64 ? 64 : c);
}

// Sets the cruise speed (steps/s, > 0) and the ramp index that reaches it.
void set_cruise(uint32_t speed) {
  const uint32_t accel = static_cast<uint32_t>(settings::config.accel);
  ramp_k = kQ8CyclesPerSecond * sqrtf(2.0f / static_cast<float>(accel));
  n_cruise = static_cast<uint32_t>((static_cast<float>(speed) * speed) / (2.0f * accel));
  cruise_q8 = static_cast<uint32_t>(kQ8CyclesPerSecond / static_cast<float>(speed) + 0.5f);
}

uint32_t q8(float v) {
  return static_cast<uint32_t>(v + 0.5f);
}

// Queues `count` ramp steps from index n upwards (accelerate) or downwards (decelerate).
void push_ramp(uint32_t count, bool up) {
  const uint32_t a = up ? n : n - count;  // ramp indices covered: a .. a + count
  stepper::Segment s;
  s.count = static_cast<uint16_t>(count);
  s.dir = dir;
  s.ramp = up ? 1 : -1;
  s.ramp_end = up ? n + count : n - count;
  if (count == 1) {
    s.interval = q8(ramp_interval(a));
    s.add = 0;
  } else {
    // Four square roots give the segment's exact total and its end intervals.
    const float sa = sqrtf(static_cast<float>(a));
    const float sa1 = sqrtf(static_cast<float>(a + 1));
    const float sb = sqrtf(static_cast<float>(a + count));
    const float sb1 = sqrtf(static_cast<float>(a + count - 1));
    const float total = ramp_k * static_cast<float>(count) / (sa + sb);
    const float low_end = ramp_k / (sa + sa1);  // step a -> a + 1, the slowest
    const float high_end = ramp_k / (sb1 + sb);
    const float first = up ? low_end : high_end;
    const float last = up ? high_end : low_end;
    const float slope = (last - first) / static_cast<float>(count - 1);
    s.add = static_cast<int32_t>(slope >= 0 ? slope + 0.5f : slope - 0.5f);
    // The first interval absorbs the rounding of `add`, so the segment's total stays exact.
    const float sum_adds =
        static_cast<float>(s.add) * (static_cast<float>(count) * (count - 1) / 2);
    s.interval = q8((total - sum_adds) / static_cast<float>(count));
  }
  stepper::push(s);
  n = up ? n + count : n - count;
}

// Queues `count` steps at a constant interval.
void push_steady(uint32_t count, uint32_t interval) {
  stepper::Segment s;
  s.count = static_cast<uint16_t>(count);
  s.dir = dir;
  s.interval = interval;
  s.add = 0;
  s.ramp = 0;
  s.ramp_end = n;
  stepper::push(s);
}

uint32_t min_u32(uint32_t a, uint32_t b) {
  return a < b ? a : b;
}

// Steady steps at the cruise speed: about 10 ms of them, so a stop is not delayed long.
uint32_t cruise_chunk() {
  return min_u32(16000000UL * 256 / 100 / cruise_q8 + 1, 60000);
}

// One segment of a move; the invariant left >= n keeps a full deceleration possible.
void plan_move() {
  if (left == 0) {
    mode = Mode::kIdle;
    return;
  }
  uint32_t count;
  if (left == n) {
    count = min_u32(n, ramp_limit(n));
    push_ramp(count, false);
  } else if (n < n_cruise && left >= n + 2) {
    count = min_u32(min_u32(n_cruise - n, (left - n - 2) / 2 + 1), ramp_limit(n));
    push_ramp(count, true);
  } else if (n == n_cruise) {
    count = min_u32(left - n, cruise_chunk());
    push_steady(count, cruise_q8);
  } else {
    count = 1;  // one step between ramp up and ramp down at the speed reached
    push_steady(1, q8(ramp_interval(n)));
  }
  left -= count;
}

// One segment towards the spin speed, through rest when the direction changes.
void plan_spin() {
  const uint32_t target = dir == spin_dir ? n_cruise : 0;
  if (n == 0 && dir != spin_dir) dir = spin_dir;
  if (n > target) {
    push_ramp(min_u32(n - target, ramp_limit(n)), false);
  } else if (n < n_cruise && dir == spin_dir) {
    push_ramp(min_u32(n_cruise - n, ramp_limit(n)), true);
  } else {
    push_steady(cruise_chunk(), cruise_q8);
  }
}

void plan_stop() {
  if (n == 0) {
    mode = Mode::kIdle;
    return;
  }
  push_ramp(min_u32(n, ramp_limit(n)), false);
}

}  // namespace

void init() {
  mode = Mode::kIdle;
  n = 0;
  left = 0;
  dir = 1;
}

void move(int32_t steps) {
  set_cruise(static_cast<uint32_t>(settings::config.max_speed));
  n = 0;
  dir = steps >= 0 ? 1 : -1;
  left = static_cast<uint32_t>(steps >= 0 ? steps : -steps);
  mode = Mode::kMove;
  fill(2);  // the first segments at once, the rest from the main loop after the reply
}

void spin(int32_t speed) {
  if (mode != Mode::kSpin && mode != Mode::kStop) n = 0;
  if (n == 0) dir = speed >= 0 ? 1 : -1;
  set_cruise(static_cast<uint32_t>(speed >= 0 ? speed : -speed));
  spin_dir = speed >= 0 ? 1 : -1;
  mode = Mode::kSpin;
  fill(2);
}

void stop() {
  if (mode == Mode::kIdle) return;
  n = stepper::cut(&dir);  // decelerate from the step running now, not from the queue's end
  left = 0;
  mode = Mode::kStop;
  fill(1);  // the running segment ends within about 2 ms: the deceleration must follow it
}

bool active() {
  return mode != Mode::kIdle;
}

void fill(uint8_t max_segments) {
  for (uint8_t i = 0; i < max_segments && mode != Mode::kIdle && !stepper::queue_full(); ++i) {
    switch (mode) {
      case Mode::kMove:
        plan_move();
        break;
      case Mode::kSpin:
        plan_spin();
        break;
      case Mode::kStop:
        plan_stop();
        break;
      case Mode::kIdle:
        break;
    }
  }
}

int32_t speed() {
  if (mode == Mode::kIdle || n == 0) return 0;
  const float v = n >= n_cruise ? kQ8CyclesPerSecond / static_cast<float>(cruise_q8)
                                : kQ8CyclesPerSecond / ramp_interval(n);
  return dir * static_cast<int32_t>(v + 0.5f);
}

int32_t remaining() {
  return mode == Mode::kMove ? static_cast<int32_t>(left) : 0;
}

}  // namespace planner
