#include "command.h"

#include "protocol/line.h"
#include "report.h"
#include "version.h"

namespace command {
namespace {

proto::LineReaderWithBuffer<proto::kMaxCommandLine> reader;

void execute(const proto::Line& line) {
  if (line.word_is(PROTO_STR("INFO"))) {
    proto::LineWriter reply = report::begin(PROTO_STR("ok"));
    if (line.has_seq) reply.seq(line.seq);
    reply.field(PROTO_STR("proto"), proto::kProtocolVersion)
        .field(PROTO_STR("fw"), PROTO_STR(FIRMWARE_VERSION));
    report::send(reply);
    return;
  }
  report::error(line.has_seq, line.seq, proto::Error::kUnknownCommand);
}

}  // namespace

void receive(char c) {
  switch (reader.feed(c)) {
    case proto::FeedResult::kPending: break;
    case proto::FeedResult::kLine: execute(reader.line()); break;
    case proto::FeedResult::kError: report::error(false, 0, reader.error()); break;
  }
}

}  // namespace command
