#include "report.h"

#include "hal.h"
#include "version.h"

namespace report {
namespace {
char tx_line[proto::kMaxBoardLine];
}

proto::LineWriter begin(proto::FlashStr word) {
  proto::LineWriter line(tx_line, sizeof tx_line);
  line.word(word);
  return line;
}

void send(proto::LineWriter& line) {
  const uint8_t len = line.finish();
  if (len > 0) hal::serial_write(tx_line, len);
}

void boot() {
  proto::LineWriter line = begin(PROTO_STR("@boot"));
  line.field(PROTO_STR("proto"), proto::kProtocolVersion).field(PROTO_STR("fw"), PROTO_STR(FIRMWARE_VERSION));
  send(line);
}

void error(bool has_seq, uint16_t seq, proto::Error e) {
  proto::LineWriter line = begin(PROTO_STR("err"));
  if (has_seq) line.seq(seq);
  line.field(PROTO_STR("code"), static_cast<int32_t>(e)).field(PROTO_STR("msg"), proto::error_text(e));
  send(line);
}

}  // namespace report
