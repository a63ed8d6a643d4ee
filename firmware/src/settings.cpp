#include "settings.h"

#include <stddef.h>

#include "hal.h"
#include "machine_defaults.h"
#include "protocol/line.h"

namespace settings {

Config config;

namespace {

constexpr uint8_t kVersion = 1;  // bump when Config changes layout or meaning
constexpr uint16_t kAddress = 0;
constexpr int32_t kMaxStepRate = 30000;  // steps/s

// One GET/SET key: where it lives in Config and its accepted range.
struct Key {
  char name[13];
  uint8_t offset;
  uint8_t size;
  int32_t min;
  int32_t max;
};

#define KEY(name, field, lo, hi) \
  { name, offsetof(Config, field), sizeof(Config::field), lo, hi }
const Key kKeys[] PROTO_FLASH_ATTR = {
    KEY("motor", motor, 0, 1),
    KEY("steps_rev", steps_rev, 4, 10000),
    KEY("step_mode", step_mode, 1, 2),
    KEY("invert", invert, 0, 1),
    KEY("gear_motor", gear_motor, 1, 10000),
    KEY("gear_platter", gear_platter, 1, 10000),
    KEY("max_speed", max_speed, 1, 1000000),
    KEY("accel", accel, 10, 1000000),
    KEY("run_duty", run_duty, 0, 255),
    KEY("hold_duty", hold_duty, 0, 255),
    KEY("settle_ms", settle_ms, 0, 10000),
    KEY("idle_ms", idle_ms, 0, 3600000),
    KEY("pwm_min", pwm_min, 0, 255),
    KEY("pwm_max", pwm_max, 1, 255),
    KEY("encoder_cpr", encoder_cpr, 0, 1000000),
    KEY("kp", kp, 0, 10000),
    KEY("ki", ki, 0, 10000),
    KEY("home_switch", home_switch, 0, 1),
    KEY("home_speed", home_speed, 1, 30000),
    KEY("pos_ms", pos_ms, 20, 10000),
};
#undef KEY
constexpr uint8_t kKeyCount = sizeof kKeys / sizeof kKeys[0];
static_assert(sizeof(Config) % 4 == 0, "Config must need no tail padding");

// The EEPROM record at address 0; Config first, so that no padding differs between compilers.
struct Record {
  Config config;
  uint8_t version;
  uint8_t size;
  uint16_t crc;
};

Key key(uint8_t i) {
  Key k;
  proto::flash_read(&k, &kKeys[i], sizeof k);
  return k;
}

uint16_t record_crc(const Record& r) {
  return crc16(reinterpret_cast<const uint8_t*>(&r), offsetof(Record, crc));
}

int32_t read_field(const Config& c, const Key& k) {
  const uint8_t* p = reinterpret_cast<const uint8_t*>(&c) + k.offset;
  if (k.size == 1) return *p;
  if (k.size == 2) return *reinterpret_cast<const uint16_t*>(p);
  return *reinterpret_cast<const int32_t*>(p);
}

void write_field(Config* c, const Key& k, int32_t v) {
  uint8_t* p = reinterpret_cast<uint8_t*>(c) + k.offset;
  if (k.size == 1)
    *p = static_cast<uint8_t>(v);
  else if (k.size == 2)
    *reinterpret_cast<uint16_t*>(p) = static_cast<uint16_t>(v);
  else
    *reinterpret_cast<int32_t*>(p) = v;
}

// A DC motor without encoder counts its estimated angle in milli-degrees.
int32_t units_num(const Config& c) {
  if (c.motor == kDc && c.encoder_cpr == 0) return 360000L * c.gear_motor;
  const int32_t per_motor_turn =
      c.motor == kDc ? c.encoder_cpr : static_cast<int32_t>(c.steps_rev) * c.step_mode;
  return per_motor_turn * c.gear_platter;
}

// Relations between keys that single ranges cannot express.
bool consistent(const Config& c) {
  if (c.pwm_min > c.pwm_max) return false;
  // The step ISR's budget (about 30 kHz with serial traffic) bounds the stepper's speed.
  if (c.motor == kStepper && c.max_speed > kMaxStepRate) return false;
  // At least one unit per platter turn, and products that fit 32 bits.
  const int64_t per_rev =
      static_cast<int64_t>(c.motor == kDc ? c.encoder_cpr : c.steps_rev * c.step_mode) *
      c.gear_platter;
  return per_rev < 2147483647LL && units_num(c) >= c.gear_motor;
}

// n / d rounded to nearest, halves away from zero (d > 0).
int64_t div_round(int64_t n, int64_t d) {
  return n >= 0 ? (n + d / 2) / d : -((-n + d / 2) / d);
}

}  // namespace

uint16_t crc16(const uint8_t* data, uint16_t len) {
  // Bitwise CRC-16/CCITT-FALSE: avr-libc has one in <util/crc16.h>, the host has none that is
  // portable C++14 without heap, and 20 lines do not justify a table.
  uint16_t crc = 0xFFFF;
  for (uint16_t i = 0; i < len; ++i) {
    crc ^= static_cast<uint16_t>(data[i]) << 8;
    for (uint8_t b = 0; b < 8; ++b) {
      crc = (crc & 0x8000) ? static_cast<uint16_t>((crc << 1) ^ 0x1021)
                           : static_cast<uint16_t>(crc << 1);
    }
  }
  return crc;
}

void load_defaults() {
  config.motor = MACHINE_MOTOR_TYPE;
  config.steps_rev = MACHINE_STEPS_PER_REV;
  config.step_mode = MACHINE_STEP_MODE;
  config.invert = MACHINE_INVERT_DIRECTION;
  config.gear_motor = MACHINE_GEAR_MOTOR_TEETH;
  config.gear_platter = MACHINE_GEAR_PLATTER_TEETH;
  config.max_speed = MACHINE_MAX_SPEED;
  config.accel = MACHINE_ACCELERATION;
  config.run_duty = MACHINE_RUN_DUTY;
  config.hold_duty = MACHINE_HOLD_DUTY;
  config.settle_ms = MACHINE_SETTLE_MS;
  config.idle_ms = MACHINE_IDLE_TIMEOUT_MS;
  config.pwm_min = MACHINE_DC_PWM_MIN;
  config.pwm_max = MACHINE_DC_PWM_MAX;
  config.encoder_cpr = MACHINE_ENCODER_CPR;
  config.kp = 32;
  config.ki = 768;
  config.home_switch = 1;
  config.home_speed = MACHINE_MAX_SPEED / 4 > 0 ? MACHINE_MAX_SPEED / 4 : 1;
  config.pos_ms = 100;
}

bool load() {
  Record r;
  hal::eeprom_read(kAddress, &r, sizeof r);
  if (r.version != kVersion || r.size != sizeof(Config) || r.crc != record_crc(r) ||
      !consistent(r.config)) {
    load_defaults();
    return false;
  }
  config = r.config;
  return true;
}

bool save() {
  Record r;
  r.version = kVersion;
  r.size = sizeof(Config);
  r.config = config;
  r.crc = record_crc(r);
  hal::eeprom_write(kAddress, &r, sizeof r);
  Record back;
  hal::eeprom_read(kAddress, &back, sizeof back);
  const uint8_t* a = reinterpret_cast<const uint8_t*>(&r);
  const uint8_t* b = reinterpret_cast<const uint8_t*>(&back);
  for (uint16_t i = 0; i < sizeof r; ++i) {
    if (a[i] != b[i]) return false;
  }
  return true;
}

uint8_t key_count() {
  return kKeyCount;
}

proto::FlashStr key_name(uint8_t i) {
  return proto::FlashStr::of(kKeys[i].name);
}

int8_t find_key(const char* text, uint8_t len) {
  for (uint8_t i = 0; i < kKeyCount; ++i) {
    if (proto::text_equals(text, len, key_name(i))) return static_cast<int8_t>(i);
  }
  return -1;
}

int32_t get(uint8_t i) {
  return read_field(config, key(i));
}

proto::Error set(uint8_t i, int32_t value) {
  const Key k = key(i);
  if (value < k.min || value > k.max) return proto::Error::kOutOfRange;
  Config candidate = config;
  write_field(&candidate, k, value);
  if (!consistent(candidate)) return proto::Error::kOutOfRange;
  config = candidate;
  return proto::Error::kNone;
}

int32_t units_per_rev_num() {
  return units_num(config);
}
int32_t units_per_rev_den() {
  return config.gear_motor;
}

bool mdeg_to_units(int32_t mdeg, int32_t* units) {
  const int64_t n = static_cast<int64_t>(mdeg) * units_per_rev_num();
  const int64_t d = static_cast<int64_t>(360000) * units_per_rev_den();
  const int64_t q = div_round(n, d);
  if (q > 2147483647LL || q < -2147483647LL) return false;
  *units = static_cast<int32_t>(q);
  return true;
}

int32_t units_to_mdeg(int32_t units) {
  const int32_t num = units_per_rev_num();
  if (num <= 0) return 0;
  const int64_t n = static_cast<int64_t>(units) * 360000 * units_per_rev_den();
  const int64_t q = div_round(n, num);
  if (q > 2147483647LL) return 2147483647L;
  if (q < -2147483647LL) return -2147483647L;
  return static_cast<int32_t>(q);
}

}  // namespace settings
