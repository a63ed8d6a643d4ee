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

// A well-formed number beyond what the command allows is out_of_range (9), whatever its size:
// even one that does not fit 32 bits. bad_value (8) is only for text that is not a number of the
// right form. Neither moves anything.
TEST(Command, NumbersBeyondTheirRangeAreOutOfRangeAndMoveNothing) {
  Board b;
  const char* const out_of_range[] = {
      "MOVE deg=3000000",         // 3e9 milli-degrees: beyond 32 bits once in milli-units
      "MOVE deg=99999999999",     // more digits than any 32-bit value
      "MOVE deg=-12345678901.5",  // with a fraction
      "MOVE steps=2147483648",    // INT32_MAX + 1
      "MOVE steps=-99999999999999999",
      "MOVR deg=-2147483.648",  // fits 32 bits in milli-units, the step target does not
      "MOVR steps=+99999999999",
      "SPIN rpm=99999999",
      "SPIN speed=900",  // above max_speed (800)
      "SPIN speed=2147483648",
      "SPIN speed=-99999999999",
      "SESSION id=65536",
      "SESSION id=99999999999",
  };
  for (const char* command : out_of_range) {
    expect_error(b.command(command), proto::Error::kOutOfRange);
    b.run_ms(20);
    const Msg st = b.status();
    EXPECT_EQ(st.get("state"), "idle") << command;
    EXPECT_EQ(st.num("pos"), 0) << command;
    EXPECT_EQ(st.num("speed"), 0) << command;
  }
  EXPECT_EQ(b.command("SESSION").num("session"), 0);
  EXPECT_TRUE(b.take("@done").empty());
  EXPECT_TRUE(fake_hal::take_steps().empty());

  const char* const not_numbers[] = {
      "MOVE deg=1.2.3", "MOVE deg=--1",  "MOVE deg=1e9",  "MOVE deg=0x10",
      "MOVE deg=+",     "MOVE deg=4.",   "MOVE deg=.5",   "MOVE deg=99999999999.1234",
      "MOVR steps=1.0", "MOVR steps=9-", "SPIN rpm=fast", "SPIN speed=1.5",
      "SESSION id=1a",  "SESSION id=-",
  };
  for (const char* command : not_numbers) expect_error(b.command(command), proto::Error::kBadValue);
  EXPECT_EQ(b.status().num("pos"), 0);
  EXPECT_TRUE(fake_hal::take_steps().empty());

  // Leading zeros do not make a small number large.
  const Msg ok = b.command("MOVE steps=0000000000007");
  EXPECT_EQ(ok.word, "ok") << ok.raw;
  EXPECT_EQ(b.wait_event("@done").num("pos"), 7);
}

// A NUL byte is a byte outside printable ASCII like any other: the line is refused with
// bad_character (no seq) and not executed, never read as if the NUL were not there.
TEST(Command, NulByteRefusesTheLineInsteadOfVanishing) {
  Board b;
  const std::string nul(1, '\0');
  // A NUL that arrived inside a checksummed line: without it the checksum matches.
  std::string line = test::framed("N40 MOVE steps=10");
  line.insert(line.find("10") + 1, nul);
  b.bytes(line);
  b.run_ms(5);
  auto errors = b.take("err");
  ASSERT_EQ(errors.size(), 1u);
  expect_error(errors[0], proto::Error::kBadCharacter);
  EXPECT_FALSE(errors[0].has_seq);
  EXPECT_TRUE(b.take("ok").empty());

  // A person's line without checksum: "MOVE steps=1\0 0" is not a move either.
  expect_error(b.command("MOVE steps=1" + nul + " 0", false), proto::Error::kBadCharacter);
  expect_error(b.command(nul + "STATUS", false), proto::Error::kBadCharacter);
  expect_error(b.command("SET accel=1" + nul + "00", false), proto::Error::kBadCharacter);
  // A line of NULs only is not a blank line.
  expect_error(b.command(nul + nul, false), proto::Error::kBadCharacter);
  // Other bytes outside printable ASCII, for the record.
  expect_error(b.command("STATUS\x7f", false), proto::Error::kBadCharacter);
  expect_error(b.command("STATUS\xff", false), proto::Error::kBadCharacter);
  expect_error(b.command("STATUS\x1b", false), proto::Error::kBadCharacter);

  b.run_ms(500);
  EXPECT_TRUE(b.take("@done").empty());
  EXPECT_TRUE(fake_hal::take_steps().empty());
  EXPECT_EQ(b.command("GET accel").num("accel"), 1600);
  // The next line is read normally, and the sequence number refused above is a new command.
  const Msg move = b.command("N40 MOVE steps=10");
  EXPECT_EQ(move.word, "ok") << move.raw;
  EXPECT_EQ(b.wait_event("@done").num("pos"), 10);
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
