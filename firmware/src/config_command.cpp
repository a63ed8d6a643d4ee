// The configuration verbs: GET, SET, SAVE, DEFAULTS (declared in command.cpp's table).
#include "machine.h"
#include "protocol/line.h"
#include "report.h"
#include "settings.h"

namespace command {

using proto::Error;
using proto::Line;
using proto::LineWriter;

// In command.cpp: a value as a number (milli-units or integer), kBadValue or kOutOfRange.
Error number_value(const proto::Field& f, bool milli, int32_t* v);

namespace {

constexpr uint8_t kKeysPerEvent = 5;  // `@cfg` lines stay well inside kMaxBoardLine

// What a position means: when it changes, positions and homing are forgotten.
bool same_geometry(const settings::Config& a, const settings::Config& b) {
  return a.motor == b.motor && a.steps_rev == b.steps_rev && a.step_mode == b.step_mode &&
         a.gear_motor == b.gear_motor && a.gear_platter == b.gear_platter &&
         a.encoder_cpr == b.encoder_cpr && a.invert == b.invert;
}

bool configurable_now() {
  const proto::State s = machine::state();
  return s == proto::State::kIdle || s == proto::State::kAlarm;
}

void put_value(LineWriter& out, uint8_t key) {
  out.field(settings::key_name(key), settings::get(key));
}

}  // namespace

// GET <key>...: `ok key=value...`; GET alone: `@cfg` events with every key, then `ok keys=<n>`.
Error get(const Line& line, LineWriter& out) {
  if (line.field_count == 0) {
    for (uint8_t i = 0; i < settings::key_count(); i += kKeysPerEvent) {
      LineWriter& event = report::event(PROTO_STR("@cfg"));
      for (uint8_t k = i; k < i + kKeysPerEvent && k < settings::key_count(); ++k)
        put_value(event, k);
      report::send_event();
    }
    out.field(PROTO_STR("keys"), settings::key_count());
    return Error::kNone;
  }
  if (line.field_count > 4) return Error::kBadArgument;
  for (uint8_t i = 0; i < line.field_count; ++i) {
    const proto::Field& f = line.fields[i];
    const int8_t key = settings::find_key(f.key, f.key_len);
    if (f.value != nullptr || key < 0) return Error::kBadArgument;
    put_value(out, static_cast<uint8_t>(key));
  }
  return Error::kNone;
}

// SET key=value...: all or nothing; only at rest.
Error set(const Line& line, LineWriter& out) {
  if (line.field_count == 0) return Error::kMissingArgument;
  if (!configurable_now()) return Error::kWrongState;
  const settings::Config before = settings::config;
  Error e = Error::kNone;
  for (uint8_t i = 0; i < line.field_count && e == Error::kNone; ++i) {
    const proto::Field& f = line.fields[i];
    const int8_t key = settings::find_key(f.key, f.key_len);
    int32_t value;
    if (f.value == nullptr || key < 0) {
      e = Error::kBadArgument;
    } else if ((e = number_value(f, false, &value)) == Error::kNone) {
      e = settings::set(static_cast<uint8_t>(key), value);
    }
  }
  if (e != Error::kNone) {
    settings::config = before;
    return e;
  }
  for (uint8_t i = 0; i < line.field_count; ++i) {
    put_value(out,
              static_cast<uint8_t>(settings::find_key(line.fields[i].key, line.fields[i].key_len)));
  }
  if (!same_geometry(before, settings::config)) machine::reconfigured();
  return Error::kNone;
}

Error save(const Line& line, LineWriter&) {
  if (line.field_count) return Error::kBadArgument;
  if (!configurable_now()) return Error::kWrongState;
  return settings::save() ? Error::kNone : Error::kStorage;
}

Error defaults(const Line& line, LineWriter&) {
  if (line.field_count) return Error::kBadArgument;
  if (!configurable_now()) return Error::kWrongState;
  settings::load_defaults();
  machine::reconfigured();
  return Error::kNone;
}

}  // namespace command
