#include "command.h"

#include "machine.h"
#include "protocol/fixed.h"
#include "protocol/line.h"
#include "report.h"
#include "safety.h"
#include "settings.h"
#include "version.h"

namespace command {

using proto::Error;

// A value's text is read in two steps, so that the two errors stay apart: kBadValue when it is
// not a number of the form ([-+]digits, and for milli-units at most three decimals), kOutOfRange
// when it is one but does not fit 32 bits (each command checks its own range after).
Error number_value(const proto::Field& f, bool milli, int32_t* v) {
  const char* s = f.value;
  const uint8_t len = f.value_len;
  const auto digit = [](char c) { return c >= '0' && c <= '9'; };
  uint8_t i = 0;
  const bool sign = i < len && (s[i] == '-' || s[i] == '+');
  if (sign) ++i;
  while (i + 1 < len && s[i] == '0' && digit(s[i + 1])) ++i;  // leading zeros add nothing
  const uint8_t first = i;
  while (i < len && digit(s[i])) ++i;
  const uint8_t digits = static_cast<uint8_t>(i - first);
  if (digits == 0) return Error::kBadValue;
  if (milli && i < len && s[i] == '.') {
    const uint8_t point = i++;
    while (i < len && digit(s[i])) ++i;
    const uint8_t decimals = static_cast<uint8_t>(i - point - 1);
    if (decimals == 0 || decimals > 3) return Error::kBadValue;
  }
  if (i != len) return Error::kBadValue;
  if (digits > 10) return Error::kOutOfRange;
  // Sign, at most ten digits, point, three decimals: the codec reads it without leading zeros.
  char text[15];
  uint8_t n = 0;
  if (sign) text[n++] = s[0];
  for (uint8_t k = first; k < len; ++k) text[n++] = s[k];
  const bool fits = milli ? proto::parse_milli(text, n, v) : proto::parse_int32(text, n, v);
  return fits ? Error::kNone : Error::kOutOfRange;
}

namespace {

using proto::Field;
using proto::FlashStr;
using proto::Line;
using proto::LineWriter;

proto::LineReaderWithBuffer<proto::kMaxCommandLine> reader;

// Checks that every field is key=value with key `a` or `b` (b.p may be null), each once.
Error keys_only(const Line& line, FlashStr a, FlashStr b) {
  uint8_t seen_a = 0, seen_b = 0;
  for (uint8_t i = 0; i < line.field_count; ++i) {
    const Field& f = line.fields[i];
    if (f.value == nullptr) return Error::kBadArgument;
    if (f.key_is(a)) {
      ++seen_a;
    } else if (b.p != nullptr && f.key_is(b)) {
      ++seen_b;
    } else {
      return Error::kBadArgument;
    }
  }
  return seen_a > 1 || seen_b > 1 ? Error::kBadArgument : Error::kNone;
}

// Exactly one of keys a and b: `*which` is 0 for a, 1 for b.
Error one_of(const Line& line, FlashStr a, FlashStr b, const Field** field, uint8_t* which) {
  const Error e = keys_only(line, a, b);
  if (e != Error::kNone) return e;
  if (line.field_count == 0) return Error::kMissingArgument;
  if (line.field_count > 1) return Error::kBadArgument;
  *field = &line.fields[0];
  *which = line.fields[0].key_is(a) ? 0 : 1;
  return Error::kNone;
}

// The single bare word on/off: `*on` set.
Error on_off(const Line& line, bool* on) {
  if (line.field_count == 0) return Error::kMissingArgument;
  const Field& f = line.fields[0];
  if (line.field_count > 1 || f.value != nullptr) return Error::kBadArgument;
  if (f.key_is(PROTO_STR("on"))) {
    *on = true;
  } else if (f.key_is(PROTO_STR("off"))) {
    *on = false;
  } else {
    return Error::kBadValue;
  }
  return Error::kNone;
}

Error no_args(const Line& line) {
  return line.field_count ? Error::kBadArgument : Error::kNone;
}

Error info(const Line& line, LineWriter& out) {
  out.field(PROTO_STR("proto"), proto::kProtocolVersion)
      .field(PROTO_STR("fw"), PROTO_STR(FIRMWARE_VERSION))
      .field(PROTO_STR("caps"), PROTO_STR(FIRMWARE_CAPS))
      .field(PROTO_STR("motor"),
             settings::config.motor == settings::kDc ? PROTO_STR("dc") : PROTO_STR("stepper"))
      .field(PROTO_STR("rev_num"), settings::units_per_rev_num())
      .field(PROTO_STR("rev_den"), settings::units_per_rev_den());
  return no_args(line);
}

Error status(const Line& line, LineWriter& out) {
  report::status_fields(out);
  return no_args(line);
}

// MOVE (absolute) and MOVR (relative): deg= in degrees, or steps=.
Error move(const Line& line, LineWriter& out, bool relative) {
  const Field* f;
  uint8_t which;
  Error e = one_of(line, PROTO_STR("deg"), PROTO_STR("steps"), &f, &which);
  if (e != Error::kNone) return e;
  int32_t value;
  e = number_value(*f, which == 0, &value);
  if (e != Error::kNone) return e;
  int64_t target;
  int32_t units, mdeg;
  if (which == 0) {
    // Degrees: each target is rounded from the commanded angle, so rounding never accumulates.
    target = relative ? static_cast<int64_t>(machine::target_mdeg()) + value : value;
    if (target > 2147483647LL || target < -2147483647LL) return Error::kOutOfRange;
    mdeg = static_cast<int32_t>(target);
    if (!settings::mdeg_to_units(mdeg, &units)) return Error::kOutOfRange;
  } else {
    target = relative ? static_cast<int64_t>(machine::position()) + value : value;
    if (target > 2147483647LL || target < -2147483647LL) return Error::kOutOfRange;
    units = static_cast<int32_t>(target);
    mdeg = settings::units_to_mdeg(units);
  }
  e = machine::move_to(units, mdeg, line.has_seq, line.seq);
  if (e == Error::kNone) {
    out.field(PROTO_STR("target"), units)
        .field_milli(PROTO_STR("deg"), mdeg)
        .field(PROTO_STR("session"), static_cast<int32_t>(report::session()));
  }
  return e;
}

Error move_abs(const Line& line, LineWriter& out) {
  return move(line, out, false);
}
Error move_rel(const Line& line, LineWriter& out) {
  return move(line, out, true);
}

// SPIN rpm=<platter rpm, 3 decimals> or speed=<steps/s>, signed.
Error spin(const Line& line, LineWriter& out) {
  const Field* f;
  uint8_t which;
  Error e = one_of(line, PROTO_STR("rpm"), PROTO_STR("speed"), &f, &which);
  if (e != Error::kNone) return e;
  int32_t value;
  e = number_value(*f, which == 0, &value);
  if (e != Error::kNone) return e;
  int64_t v = value;
  if (which == 0) {
    const int64_t n = v * settings::units_per_rev_num();
    const int64_t d = static_cast<int64_t>(60000) * settings::units_per_rev_den();
    v = n >= 0 ? (n + d / 2) / d : -((-n + d / 2) / d);
  }
  if (v == 0 || v > settings::config.max_speed || v < -settings::config.max_speed) {
    return Error::kOutOfRange;
  }
  const Error r = machine::spin(static_cast<int32_t>(v), line.has_seq, line.seq);
  if (r == Error::kNone) out.field(PROTO_STR("speed"), static_cast<int32_t>(v));
  return r;
}

// SESSION [id=<1..65535>]: sets (or only reports) the host's session id, forgotten on reset.
Error session(const Line& line, LineWriter& out) {
  Error e = keys_only(line, PROTO_STR("id"), FlashStr::of(nullptr));
  if (e != Error::kNone) return e;
  if (line.field_count == 1) {
    int32_t id;
    e = number_value(line.fields[0], false, &id);
    if (e != Error::kNone) return e;
    if (id < 1 || id > 65535) return Error::kOutOfRange;
    report::set_session(static_cast<uint16_t>(id));
  }
  out.field(PROTO_STR("session"), static_cast<int32_t>(report::session()));
  return Error::kNone;
}

Error stop(const Line& line, LineWriter&) {
  const Error e = no_args(line);
  return e != Error::kNone ? e : machine::stop();
}

Error estop(const Line& line, LineWriter&) {
  const Error e = no_args(line);
  if (e == Error::kNone) safety::raise(proto::Alarm::kEstop);
  return e;
}

Error clear(const Line& line, LineWriter&) {
  const Error e = no_args(line);
  return e != Error::kNone ? e : safety::clear();
}

Error home(const Line& line, LineWriter&) {
  const Error e = no_args(line);
  return e != Error::kNone ? e : machine::home(line.has_seq, line.seq);
}

Error zero(const Line& line, LineWriter&) {
  const Error e = no_args(line);
  return e != Error::kNone ? e : machine::zero();
}

Error outputs(const Line& line, LineWriter&) {
  bool on;
  const Error e = on_off(line, &on);
  return e != Error::kNone ? e : machine::outputs(on);
}

Error manual(const Line& line, LineWriter&) {
  bool on;
  const Error e = on_off(line, &on);
  return e != Error::kNone ? e : machine::manual(on);
}

}  // namespace

// Configuration verbs live in config_command.cpp.
Error get(const Line& line, LineWriter& out);
Error set(const Line& line, LineWriter& out);
Error save(const Line& line, LineWriter& out);
Error defaults(const Line& line, LineWriter& out);

namespace {

typedef Error (*Handler)(const Line&, LineWriter&);
struct Verb {
  char name[9];
  Handler handler;
};
const Verb kVerbs[] PROTO_FLASH_ATTR = {
    {"INFO", info},       {"STATUS", status}, {"MOVE", move_abs}, {"MOVR", move_rel},
    {"SPIN", spin},       {"STOP", stop},     {"ESTOP", estop},   {"CLEAR", clear},
    {"HOME", home},       {"ZERO", zero},     {"OUT", outputs},   {"MANUAL", manual},
    {"GET", get},         {"SET", set},       {"SAVE", save},     {"DEFAULTS", defaults},
    {"SESSION", session},
};

void execute(const Line& line) {
  if (line.has_seq && report::repeat_reply(line.seq)) return;  // a retransmission: not again
  for (const Verb& entry : kVerbs) {
    if (!line.word_is(FlashStr::of(entry.name))) continue;
    Verb verb;
    proto::flash_read(&verb, &entry, sizeof verb);
    LineWriter& out = report::reply_ok(line.has_seq, line.seq);
    const Error e = verb.handler(line, out);
    if (e != Error::kNone) report::reply_error(line.has_seq, line.seq, e);
    report::send_reply(line.has_seq, line.seq);
    return;
  }
  report::reply_error(line.has_seq, line.seq, Error::kUnknownCommand);
  report::send_reply(line.has_seq, line.seq);
}

}  // namespace

void init() {
  reader.reset();
}

void receive(char c) {
  switch (reader.feed(c)) {
    case proto::FeedResult::kPending:
      break;
    case proto::FeedResult::kLine:
      execute(reader.line());
      break;
    case proto::FeedResult::kError:
      report::framing_error(reader.error());
      break;
  }
}

void overflow() {
  reader.reset();
  report::framing_error(Error::kRxOverflow);
}

}  // namespace command
