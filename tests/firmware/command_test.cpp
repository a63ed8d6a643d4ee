#include "command.h"

#include <gtest/gtest.h>

#include <string>

#include "fake_hal.h"
#include "protocol/line.h"

namespace {

// Sends a command line to the firmware core and parses its single reply.
struct Exchange {
  proto::LineReaderWithBuffer<proto::kMaxBoardLine> reader;
  int lines = 0;

  void send(const std::string& bytes) {
    fake_hal::take_output();
    for (char c : bytes) command::receive(c);
    lines = 0;
    for (char c : fake_hal::take_output()) {
      const proto::FeedResult r = reader.feed(c);
      ASSERT_NE(r, proto::FeedResult::kError) << "the firmware sent a malformed line";
      lines += r == proto::FeedResult::kLine;
    }
  }
  std::string value(const char* key) {
    const proto::Field* f = reader.line().find(proto::FlashStr{key});
    return f && f->value ? std::string(f->value, f->value_len) : "";
  }
};

TEST(Command, InfoReportsTheProtocolVersionWithChecksum) {
  Exchange x;
  x.send("N5 INFO*77\n");
  ASSERT_EQ(x.lines, 1);
  EXPECT_TRUE(x.reader.line().word_is(PROTO_STR("ok")));
  EXPECT_TRUE(x.reader.line().has_checksum);
  EXPECT_EQ(x.reader.line().seq, 5);
  EXPECT_EQ(x.value("proto"), "1");
}

TEST(Command, UnknownCommandIsAnErrorWithItsSequence) {
  Exchange x;
  x.send("N6 FLY\n");
  ASSERT_EQ(x.lines, 1);
  EXPECT_TRUE(x.reader.line().word_is(PROTO_STR("err")));
  EXPECT_EQ(x.reader.line().seq, 6);
  EXPECT_EQ(x.value("code"), "5");
}

TEST(Command, DamagedLineIsAnErrorWithoutSequence) {
  Exchange x;
  x.send("N5 INFO*00\n");
  ASSERT_EQ(x.lines, 1);
  EXPECT_TRUE(x.reader.line().word_is(PROTO_STR("err")));
  EXPECT_FALSE(x.reader.line().has_seq);
  EXPECT_EQ(x.value("code"), "2");
}

}  // namespace
