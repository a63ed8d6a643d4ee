#include "report.h"

#include "hal.h"
#include "machine.h"
#include "safety.h"
#include "settings.h"
#include "version.h"

namespace report {
namespace {

char reply_line[proto::kMaxBoardLine];
uint8_t reply_length;
bool stored;  // reply_line holds the answer to stored_seq
uint16_t stored_seq;
uint16_t session_id;
proto::LineWriter reply_writer(reply_line, sizeof reply_line);

char event_line[proto::kMaxBoardLine];
proto::LineWriter event_writer(event_line, sizeof event_line);

void start_reply(bool has_seq, uint16_t seq, proto::FlashStr word) {
  reply_writer = proto::LineWriter(reply_line, sizeof reply_line);
  reply_writer.word(word);
  if (has_seq) reply_writer.seq(seq);
}

void put(const char* line, uint8_t length) {
  if (length > 0) hal::serial_write(line, length);
}

}  // namespace

void init() {
  stored = false;
  session_id = 0;
}

uint16_t session() {
  return session_id;
}

void set_session(uint16_t id) {
  session_id = id;
}

proto::LineWriter& reply_ok(bool has_seq, uint16_t seq) {
  start_reply(has_seq, seq, PROTO_STR("ok"));
  return reply_writer;
}

proto::LineWriter& reply_error(bool has_seq, uint16_t seq, proto::Error e) {
  start_reply(has_seq, seq, PROTO_STR("err"));
  reply_writer.field(PROTO_STR("code"), static_cast<int32_t>(e))
      .field(PROTO_STR("msg"), proto::error_text(e));
  return reply_writer;
}

void send_reply(bool has_seq, uint16_t seq) {
  reply_length = reply_writer.finish();
  stored = has_seq && reply_length > 0;
  stored_seq = seq;
  put(reply_line, reply_length);
}

bool repeat_reply(uint16_t seq) {
  if (!stored || seq != stored_seq) return false;
  put(reply_line, reply_length);
  return true;
}

void framing_error(proto::Error e) {
  proto::LineWriter& line = event(PROTO_STR("err"));
  line.field(PROTO_STR("code"), static_cast<int32_t>(e))
      .field(PROTO_STR("msg"), proto::error_text(e));
  send_event();
}

proto::LineWriter& event(proto::FlashStr word) {
  event_writer = proto::LineWriter(event_line, sizeof event_line);
  event_writer.word(word);
  return event_writer;
}

void send_event() {
  put(event_line, event_writer.finish());
}

void boot() {
  // A line end first: a reset cuts the line it was sending, and the host would read that half
  // line and the banner as one damaged line.
  hal::serial_write("\n", 1);
  event(PROTO_STR("@boot"))
      .field(PROTO_STR("proto"), proto::kProtocolVersion)
      .field(PROTO_STR("fw"), PROTO_STR(FIRMWARE_VERSION))
      .field(PROTO_STR("caps"), PROTO_STR(FIRMWARE_CAPS));
  send_event();
}

void alarm(proto::Alarm a) {
  event(PROTO_STR("@alarm"))
      .field(PROTO_STR("code"), static_cast<int32_t>(a))
      .field(PROTO_STR("msg"), proto::alarm_text(a));
  send_event();
}

void status_fields(proto::LineWriter& line) {
  const int32_t pos = machine::position();
  line.field(PROTO_STR("state"), proto::state_text(machine::state()))
      .field(PROTO_STR("pos"), pos)
      .field_milli(PROTO_STR("deg"), settings::units_to_mdeg(pos))
      .field(PROTO_STR("speed"), machine::speed())
      .field(PROTO_STR("alarm"), proto::alarm_text(safety::alarm()))
      .field(PROTO_STR("out"), machine::outputs_on() ? PROTO_STR("on") : PROTO_STR("off"))
      .field(PROTO_STR("homed"), machine::homed() ? 1 : 0);
  const int32_t unc = machine::uncertainty_mdeg();
  if (unc != 0) line.field_milli(PROTO_STR("unc"), unc);
}

}  // namespace report
