#include "stepper.h"

#include "hal.h"
#include "settings.h"

namespace stepper {
namespace {

// Half-step sequence: A+, A+B+, B+, A-B+, A-, A-B-, B-, A+B-; IN1/IN2 drive coil A, IN3/IN4 B.
const uint8_t kHalfStep[8] PROTO_FLASH_ATTR = {0x1, 0x5, 0x4, 0x6, 0x2, 0xA, 0x8, 0x9};

Segment queue[kQueueSize];
volatile uint8_t head;  // next free slot (main loop)
volatile uint8_t tail;  // next segment to load (ISR)
volatile bool timer_on;

// The segment being executed: owned by the ISR while timer_on.
uint32_t interval;
int32_t add;
uint16_t left;
int8_t dir;
uint32_t ramp_end;
int8_t ramp;
uint8_t fraction;    // sub-cycle remainder carried from step to step, so time never drifts
uint8_t phase_step;  // 1 half step, 2 full step
uint8_t phase;       // 0..7
volatile int32_t pos;

void output_phase() {
  uint8_t pattern;
  proto::flash_read(&pattern, &kHalfStep[phase], 1);
  hal::set_bridge_inputs(pattern);
}

void load(const Segment& s) {
  interval = s.interval;
  add = s.add;
  left = s.count;
  dir = s.dir;
  ramp_end = s.ramp_end;
  ramp = s.ramp;
}

// Cycles until the next step of the loaded segment, with the sub-cycle remainder carried.
uint32_t next_cycles() {
  const uint32_t t = interval + fraction;
  fraction = static_cast<uint8_t>(t);
  return t >> 8;
}

}  // namespace

void init() {
  hal::step_timer_stop();
  head = tail = 0;
  timer_on = false;
  pos = 0;
  phase = 1;  // odd: valid in full-step mode too
  fraction = 0;
}

bool queue_full() {
  return static_cast<uint8_t>(head - tail) >= kQueueSize;
}

void push(const Segment& s) {
  if (s.count == 0) return;
  // Single producer, single consumer: the slot is written before head moves, so the running
  // ISR needs no lock (a lock here would delay steps).
  queue[head & (kQueueSize - 1)] = s;
  __atomic_signal_fence(__ATOMIC_SEQ_CST);  // the compiler must not move the slot's write
  head = static_cast<uint8_t>(head + 1);
  if (timer_on) return;
  const uint8_t saved = hal::irq_save();
  if (!timer_on) {  // stopped, or it stopped just before this segment arrived
    phase_step = settings::config.step_mode == 2 ? 1 : 2;
    if (phase_step == 2) phase |= 1;
    load(queue[tail & (kQueueSize - 1)]);
    tail = static_cast<uint8_t>(tail + 1);
    fraction = 0;
    timer_on = true;
    hal::step_timer_start(next_cycles());
  }
  hal::irq_restore(saved);
}

bool running() {
  return timer_on;
}

void abort() {
  const uint8_t saved = hal::irq_save();
  hal::step_timer_stop();
  timer_on = false;
  head = tail = 0;
  hal::irq_restore(saved);
}

uint32_t cut(int8_t* direction) {
  // Steps in 2 ms at the running interval (a racy read is fine for this estimate).
  const uint32_t iv = interval;
  uint32_t keep = iv ? 32000UL * 256 / iv + 1 : 1;
  if (keep > 1000) keep = 1000;
  const uint8_t saved = hal::irq_save();
  uint32_t n = 0;
  if (timer_on) {
    *direction = dir;
    head = tail;
    if (left > keep) {
      n = ramp_end - static_cast<uint32_t>(ramp * static_cast<int32_t>(left - keep));
      left = static_cast<uint16_t>(keep);
    } else {
      n = ramp_end;
    }
  }
  hal::irq_restore(saved);
  return n;
}

int32_t position() {
  // Read until two reads agree instead of locking: the step ISR must never wait.
  int32_t p;
  do {
    p = pos;
  } while (p != pos);
  return p;
}

void set_position(int32_t steps) {
  const uint8_t saved = hal::irq_save();
  pos = steps;
  hal::irq_restore(saved);
}

uint8_t coil_pattern(uint8_t p) {
  uint8_t pattern;
  proto::flash_read(&pattern, &kHalfStep[p & 7], 1);
  return pattern;
}

void energize(uint8_t duty) {
  if (duty == 0) {
    hal::set_enable_duty(0, 0);
    hal::set_bridge_inputs(0);
    return;
  }
  output_phase();
  hal::set_enable_duty(duty, duty);
}

uint32_t on_timer() {
  if (!timer_on) return 0;
  // The step: the motor turns the other way round when the configuration says so.
  const int8_t coil_dir = settings::config.invert ? static_cast<int8_t>(-dir) : dir;
  phase = static_cast<uint8_t>((phase + (coil_dir > 0 ? phase_step : 8 - phase_step)) & 7);
  output_phase();
  pos += dir;
  if (--left != 0) {
    interval += add;
    return next_cycles();
  }
  if (head == tail) {
    timer_on = false;
    return 0;
  }
  load(queue[tail & (kQueueSize - 1)]);
  tail = static_cast<uint8_t>(tail + 1);
  return next_cycles();
}

}  // namespace stepper
