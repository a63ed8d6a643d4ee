// Protocol handling: every verb's reply, every error code the command layer can give, framing
// errors, dedupe of retransmissions, receive overflow and the real-time bytes.
#include <gtest/gtest.h>

#include <string>

#include "fake_hal.h"
#include "protocol/codes.h"
#include "test_board.h"

namespace {

using test::Board;
using test::Msg;

void expect_error(const Msg& m, proto::Error e) {
  EXPECT_EQ(m.word, "err") << m.raw;
  EXPECT_EQ(m.num("code"), static_cast<long>(e)) << m.raw;
  EXPECT_EQ(m.get("msg"), proto::error_text(e).p) << m.raw;
}

TEST(Command, BootBannerNamesProtocolFirmwareAndCapabilities) {
  Board b;
  ASSERT_FALSE(b.lines().empty());
  const Msg& boot = b.lines().front();
  EXPECT_EQ(boot.word, "@boot");
  EXPECT_EQ(boot.num("proto"), 1);
  EXPECT_FALSE(boot.get("fw").empty());
  EXPECT_NE(boot.get("caps").find("stepper"), std::string::npos);
}

TEST(Command, InfoReportsTheProtocolVersionWithChecksum) {
  Board b;
  const Msg m = b.command("N5 INFO");
  EXPECT_EQ(m.word, "ok");
  EXPECT_EQ(m.seq, 5);
  EXPECT_EQ(m.num("proto"), 1);
  EXPECT_EQ(m.get("motor"), "stepper");
  EXPECT_EQ(m.num("rev_num") / m.num("rev_den"), 2400);  // 200 x 2 x 96 / 16
}

TEST(Command, PersonMayOmitSequenceAndChecksum) {
  Board b;
  const Msg m = b.command("status", false);
  EXPECT_EQ(m.word, "ok");
  EXPECT_FALSE(m.has_seq);
  EXPECT_EQ(m.get("state"), "idle");
  EXPECT_EQ(m.num("pos"), 0);
}

TEST(Command, FramingErrorsHaveNoSequence) {
  Board b;
  Msg m = b.command("N6 INFO*00", false);
  expect_error(m, proto::Error::kBadChecksum);
  EXPECT_FALSE(m.has_seq);
  expect_error(b.command("N7 " + std::string(90, 'X'), false), proto::Error::kLineTooLong);
  expect_error(b.command("N8 IN\x01"
                         "FO",
                         false),
               proto::Error::kBadCharacter);
  expect_error(b.command("N9 INFO*1", false), proto::Error::kBadSyntax);
}

TEST(Command, VerbAndArgumentErrors) {
  Board b;
  Msg m = b.command("N6 FLY");
  expect_error(m, proto::Error::kUnknownCommand);
  EXPECT_EQ(m.seq, 6);
  expect_error(b.command("MOVE"), proto::Error::kMissingArgument);
  expect_error(b.command("MOVE deg=1 steps=2"), proto::Error::kBadArgument);
  expect_error(b.command("MOVE speed=2"), proto::Error::kBadArgument);
  expect_error(b.command("MOVE deg=1 deg=2"), proto::Error::kBadArgument);
  expect_error(b.command("STATUS now"), proto::Error::kBadArgument);
  expect_error(b.command("MOVE deg=1.2345"), proto::Error::kBadValue);
  expect_error(b.command("MOVE steps=1.5"), proto::Error::kBadValue);
  expect_error(b.command("MOVE deg=abc"), proto::Error::kBadValue);
  expect_error(b.command("OUT maybe"), proto::Error::kBadValue);
  expect_error(b.command("OUT"), proto::Error::kMissingArgument);
  expect_error(b.command("SPIN rpm=0"), proto::Error::kOutOfRange);
  expect_error(b.command("SPIN rpm=1000"), proto::Error::kOutOfRange);  // 40,000 steps/s
  ASSERT_EQ(b.command("SET steps_rev=10000 gear_platter=10000 gear_motor=1").word, "ok");
  expect_error(b.command("MOVE deg=2000000"), proto::Error::kOutOfRange);  // 1.1e12 steps
}

TEST(Command, RetransmittedCommandIsAnsweredAgainNotExecutedTwice) {
  Board b;
  const Msg first = b.command("N10 MOVR steps=100");
  ASSERT_EQ(first.word, "ok");
  const Msg again = b.command("N10 MOVR steps=100");
  EXPECT_EQ(again.raw, first.raw);
  b.wait_event("@done");
  EXPECT_EQ(b.status().num("pos"), 100);
  EXPECT_TRUE(b.take("@done").empty());
  // A new sequence number is a new command.
  ASSERT_EQ(b.command("N11 MOVR steps=100").word, "ok");
  EXPECT_EQ(b.wait_event("@done").num("pos"), 200);
}

TEST(Command, ErrorReplyIsAlsoRepeatedForItsSequence) {
  Board b;
  const Msg first = b.command("N20 FLY");
  EXPECT_EQ(b.command("N20 FLY").raw, first.raw);
}

TEST(Command, ReceiveOverflowLosesTheLineWithCode13AndRecovers) {
  Board b;
  // 300 bytes arrive before the main loop runs: the ring (128) overflows.
  b.bytes(std::string(300, 'A') + "\n");
  b.run_ms(5);
  const auto errors = b.take("err");
  ASSERT_EQ(errors.size(), 1u);
  expect_error(errors[0], proto::Error::kRxOverflow);
  EXPECT_EQ(b.command("N3 INFO").word, "ok");
}

TEST(Command, RealtimeStatusBypassesTheLineBuffer) {
  Board b;
  b.bytes("N4 IN");  // half a line waits in the buffer
  b.bytes("?");
  b.run_ms(2);
  const Msg st = b.wait_event("@status", 10);
  EXPECT_EQ(st.get("state"), "idle");
  b.bytes("FO\n");
  b.run_ms(2);
  EXPECT_TRUE(b.take("err").empty());
  const auto ok = b.take("ok");
  ASSERT_EQ(ok.size(), 1u);
  EXPECT_EQ(ok[0].seq, 4);
}

TEST(Command, CtrlXRestartsTheBoard) {
  Board b;
  b.bytes("\x18");
  EXPECT_THROW(b.run_ms(1), fake_hal::Restarted);
}

// The host's session id lives in RAM only: a reset forgets it, which is how the host notices a
// restart whose `@boot` it never received.
TEST(Command, SessionIdIsReportedByMoveAndForgottenOnReset) {
  {
    Board b;
    EXPECT_EQ(b.command("SESSION").num("session"), 0);
    EXPECT_EQ(b.command("N7 SESSION id=4242").num("session"), 4242);
    EXPECT_EQ(b.command("SESSION").num("session"), 4242);
    const Msg move = b.command("MOVE deg=4.5");
    EXPECT_EQ(move.word, "ok") << move.raw;
    EXPECT_EQ(move.num("session"), 4242);
    expect_error(b.command("SESSION id=0"), proto::Error::kOutOfRange);
    expect_error(b.command("SESSION id=65536"), proto::Error::kOutOfRange);
    expect_error(b.command("SESSION id=x"), proto::Error::kBadValue);
    expect_error(b.command("SESSION name=1"), proto::Error::kBadArgument);
    EXPECT_EQ(b.command("SESSION").num("session"), 4242);
  }
  Board again(/*keep_eeprom=*/true);
  EXPECT_EQ(again.command("SESSION").num("session"), 0);
}

TEST(Command, GetAndSetConfiguration) {
  Board b;
  Msg m = b.command("GET max_speed accel");
  EXPECT_EQ(m.num("max_speed"), 800);
  EXPECT_EQ(m.num("accel"), 1600);
  m = b.command("SET max_speed=1200 settle_ms=100");
  EXPECT_EQ(m.word, "ok");
  EXPECT_EQ(m.num("max_speed"), 1200);
  EXPECT_EQ(b.command("GET max_speed").num("max_speed"), 1200);
  expect_error(b.command("SET max_speed=0"), proto::Error::kOutOfRange);
  expect_error(b.command("SET max_speed=40000"), proto::Error::kOutOfRange);
  expect_error(b.command("SET pwm_min=200 pwm_max=100"), proto::Error::kOutOfRange);
  expect_error(b.command("SET colour=3"), proto::Error::kBadArgument);
  expect_error(b.command("SET accel=fast"), proto::Error::kBadValue);
  expect_error(b.command("SET"), proto::Error::kMissingArgument);
  // All or nothing: the valid first key of a failed SET is not applied.
  expect_error(b.command("SET settle_ms=5 hold_duty=300"), proto::Error::kOutOfRange);
  EXPECT_EQ(b.command("GET settle_ms").num("settle_ms"), 100);
  expect_error(b.command("GET colour"), proto::Error::kBadArgument);
}

TEST(Command, GetAloneListsEveryKeyInEventsBeforeTheReply) {
  Board b;
  b.lines().clear();
  const Msg m = b.command("GET");
  const auto cfg = b.take("@cfg");
  size_t keys = 0;
  for (const Msg& c : cfg) keys += c.kv.size();
  EXPECT_EQ(static_cast<long>(keys), m.num("keys"));
  EXPECT_GE(keys, 15u);
}

TEST(Command, ConfigurationIsRefusedWhileMoving) {
  Board b;
  ASSERT_EQ(b.command("MOVE deg=90").word, "ok");
  expect_error(b.command("SET accel=100"), proto::Error::kWrongState);
  expect_error(b.command("SAVE"), proto::Error::kWrongState);
  expect_error(b.command("DEFAULTS"), proto::Error::kWrongState);
  expect_error(b.command("ZERO"), proto::Error::kWrongState);
  expect_error(b.command("OUT off"), proto::Error::kWrongState);
}

TEST(Command, SaveFailsWithStorageErrorWhenTheEepromDoesNotKeepIt) {
  Board b;
  fake_hal::break_eeprom();
  expect_error(b.command("SAVE"), proto::Error::kStorage);
}

}  // namespace
