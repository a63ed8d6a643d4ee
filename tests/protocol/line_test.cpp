#include "protocol/line.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "protocol/crc8.h"

namespace {

// Feeds a whole string; returns the result of the last byte that ended a line.
proto::FeedResult feed(proto::LineReader& reader, const std::string& bytes) {
  proto::FeedResult last = proto::FeedResult::kPending;
  for (char c : bytes) {
    const proto::FeedResult r = reader.feed(c);
    if (r != proto::FeedResult::kPending) last = r;
  }
  return last;
}

std::string with_checksum(const std::string& body) {
  char tail[8];
  std::snprintf(tail, sizeof tail, "*%02X\n", proto::crc8(body.data(), body.size()));
  return body + tail;
}

std::string field_value(const proto::Field& f) {
  return std::string(f.value, f.value_len);
}

TEST(Crc8, MatchesTheStandardCheckValue) {
  // CRC-8 with polynomial 0x07, init 0: the catalogued check value for "123456789" is 0xF4.
  EXPECT_EQ(proto::crc8("123456789", 9), 0xF4);
}

TEST(LineReader, ParsesACommandWithSequenceAndChecksum) {
  proto::LineReaderWithBuffer<proto::kMaxCommandLine> reader;
  ASSERT_EQ(feed(reader, with_checksum("N17 MOVE deg=4.5")), proto::FeedResult::kLine);
  const proto::Line& line = reader.line();
  EXPECT_TRUE(line.has_seq);
  EXPECT_EQ(line.seq, 17);
  EXPECT_TRUE(line.has_checksum);
  EXPECT_TRUE(line.word_is(PROTO_STR("move")));
  ASSERT_EQ(line.field_count, 1);
  ASSERT_NE(line.find(PROTO_STR("DEG")), nullptr);
  EXPECT_EQ(field_value(*line.find(PROTO_STR("deg"))), "4.5");
}

TEST(LineReader, AcceptsAPersonsLineWithoutSequenceOrChecksum) {
  proto::LineReaderWithBuffer<proto::kMaxCommandLine> reader;
  ASSERT_EQ(feed(reader, "  status\r\n"), proto::FeedResult::kLine);
  EXPECT_FALSE(reader.line().has_seq);
  EXPECT_FALSE(reader.line().has_checksum);
  EXPECT_TRUE(reader.line().word_is(PROTO_STR("STATUS")));
}

TEST(LineReader, ReadsTheSequenceAfterTheWordInBoardLines) {
  proto::LineReaderWithBuffer<proto::kMaxBoardLine> reader;
  ASSERT_EQ(feed(reader, with_checksum("ok N65535 pos=-12 done")), proto::FeedResult::kLine);
  const proto::Line& line = reader.line();
  EXPECT_EQ(line.seq, 65535);
  ASSERT_EQ(line.field_count, 2);
  EXPECT_EQ(field_value(line.fields[0]), "-12");
  EXPECT_EQ(line.fields[1].value, nullptr);
  EXPECT_TRUE(line.fields[1].key_is(PROTO_STR("done")));
}

TEST(LineReader, RejectsABadChecksumAndRecoversOnTheNextLine) {
  proto::LineReaderWithBuffer<proto::kMaxCommandLine> reader;
  std::string damaged = with_checksum("N3 MOVE deg=90");
  damaged[9] = '8';  // one byte changed in transit
  ASSERT_EQ(feed(reader, damaged), proto::FeedResult::kError);
  EXPECT_EQ(reader.error(), proto::Error::kBadChecksum);
  EXPECT_EQ(feed(reader, with_checksum("N3 MOVE deg=90")), proto::FeedResult::kLine);
}

TEST(LineReader, ReportsAnOverlongLineOnceAtItsEnd) {
  proto::LineReaderWithBuffer<proto::kMaxCommandLine> reader;
  int errors = 0;
  for (int i = 0; i < 1000; ++i) errors += reader.feed('A') != proto::FeedResult::kPending;
  EXPECT_EQ(errors, 0);
  EXPECT_EQ(reader.feed('\n'), proto::FeedResult::kError);
  EXPECT_EQ(reader.error(), proto::Error::kLineTooLong);
  EXPECT_EQ(feed(reader, "INFO\n"), proto::FeedResult::kLine);
}

TEST(LineReader, DefinesAnErrorForEveryKindOfGarbage) {
  struct Case {
    std::string bytes;
    proto::Error error;
  } cases[] = {
      {std::string("MO\x01VE\n"), proto::Error::kBadCharacter},
      {std::string("MO\0VE\n", 6), proto::Error::kBadCharacter},
      {std::string("MOVE\x7f\n"), proto::Error::kBadCharacter},
      {std::string("MOVE\xff\n"), proto::Error::kBadCharacter},
      {"MOVE*1\n", proto::Error::kBadSyntax},
      {"MOVE*ZZ\n", proto::Error::kBadSyntax},
      {"MOVE deg=\n", proto::Error::kBadSyntax},
      {"MOVE =4\n", proto::Error::kBadSyntax},
      {"N12\n", proto::Error::kBadSyntax},
      {"SET a b c d e f g h i j k l m\n", proto::Error::kBadArgument},
  };
  for (const Case& c : cases) {
    proto::LineReaderWithBuffer<proto::kMaxCommandLine> reader;
    EXPECT_EQ(feed(reader, c.bytes), proto::FeedResult::kError) << c.bytes;
    EXPECT_EQ(reader.error(), c.error) << c.bytes;
  }
}

// A NUL is a byte outside printable ASCII like any other: the line is refused (never read as if
// the NUL were not there, which would make "MOVE steps=1\0 0" a different command), on either
// side of the link, and the next line is read normally.
TEST(LineReader, RefusesALineWithANulByte) {
  const std::string nul(1, '\0');
  const std::string cases[] = {
      "MOVE steps=1" + nul + " 0\n",
      "MOVE steps=1" + nul + "0\n",
      nul + "\n",  // a NUL alone is not a blank line
      nul + nul + nul + "STATUS\r\n",
      "STATUS" + nul + "\n",
      "ok N5 pos=1" + nul + "2 deg=0.180*00\n",
  };
  for (const std::string& bytes : cases) {
    proto::LineReaderWithBuffer<proto::kMaxBoardLine> reader;
    EXPECT_EQ(feed(reader, bytes), proto::FeedResult::kError) << bytes;
    EXPECT_EQ(reader.error(), proto::Error::kBadCharacter) << bytes;
    EXPECT_EQ(feed(reader, with_checksum("N3 MOVE deg=90")), proto::FeedResult::kLine);
  }
  // A NUL inside a line whose checksum was computed without it: refused all the same.
  std::string line = with_checksum("ok N7 pos=12 deg=1.800");
  line.insert(line.find("12") + 1, nul);
  proto::LineReaderWithBuffer<proto::kMaxBoardLine> reader;
  EXPECT_EQ(feed(reader, line), proto::FeedResult::kError);
  EXPECT_EQ(reader.error(), proto::Error::kBadCharacter);
}

TEST(LineReader, IgnoresBlankLines) {
  proto::LineReaderWithBuffer<proto::kMaxCommandLine> reader;
  EXPECT_EQ(feed(reader, "\r\n   \n"), proto::FeedResult::kPending);
}

TEST(LineWriter, WritesALineTheReaderAccepts) {
  char buf[proto::kMaxBoardLine];
  proto::LineWriter writer(buf, sizeof buf);
  writer.word(PROTO_STR("@done"))
      .seq(9)
      .field(PROTO_STR("pos"), -400)
      .field_milli(PROTO_STR("deg"), -60000);
  const uint8_t n = writer.finish();
  ASSERT_GT(n, 0);
  EXPECT_EQ(std::string(buf, n), with_checksum("@done N9 pos=-400 deg=-60.000"));

  proto::LineReaderWithBuffer<proto::kMaxBoardLine> reader;
  ASSERT_EQ(feed(reader, std::string(buf, n)), proto::FeedResult::kLine);
  EXPECT_TRUE(reader.line().word_is(PROTO_STR("@done")));
  EXPECT_EQ(reader.line().seq, 9);
}

TEST(LineWriter, RefusesALineThatDoesNotFit) {
  char buf[16];
  proto::LineWriter writer(buf, sizeof buf);
  writer.word(PROTO_STR("ok")).field(PROTO_STR("message"), PROTO_STR("far too long for this"));
  EXPECT_EQ(writer.finish(), 0);
}

}  // namespace
