// The real turntable.elf answers the protocol (protocol/PROTOCOL.md) over its UART: banner,
// INFO, framing errors, real-time status, de-duplication of retransmitted commands.
#include <cstdlib>
#include <string>

#include "board_fixture.h"
#include "protocol/codes.h"

namespace simavr_test {
namespace {

class Protocol : public FirmwareTest {};

TEST_F(Protocol, BootBannerCarriesProtocolAndFirmwareVersion) {
  EXPECT_TRUE(boot->checksummed) << boot->raw;
  EXPECT_EQ(boot->field("proto"), std::to_string(proto::kProtocolVersion)) << boot->raw;
  ASSERT_TRUE(boot->field("fw")) << boot->raw;
  EXPECT_FALSE(boot->field("fw")->empty());
  EXPECT_TRUE(boot->field("caps")) << "the banner lists no capabilities: " << boot->raw;
  EXPECT_LT(boot->cycle, avrsim::SimulatedBoard::cycles_of(0.1)) << "banner later than 100 ms";
}

TEST_F(Protocol, InfoRepliesOkWithItsSequenceNumber) {
  console->set_next_seq(4711);
  const avrsim::ReceivedLine reply = expect_ok("INFO");
  EXPECT_EQ(reply.line.seq, 4711);
  EXPECT_TRUE(reply.checksummed) << reply.raw;
  EXPECT_EQ(reply.field("proto"), std::to_string(proto::kProtocolVersion));
  EXPECT_EQ(reply.field("fw"), boot->field("fw"));
  // A person at a terminal: no sequence number, no checksum, lower case.
  console->send_raw("info\r\n");
  const auto typed =
      console->wait_for([](const avrsim::ReceivedLine& l) { return l.is_reply(); }, 0.5);
  ASSERT_TRUE(typed) << transcript();
  EXPECT_EQ(typed->word(), "ok");
  EXPECT_FALSE(typed->line.seq);
}

TEST_F(Protocol, UnknownVerbIsAnErrorWithCodeAndText) {
  const int code = expect_err("FROBNICATE");
  EXPECT_EQ(code, static_cast<int>(proto::Error::kUnknownCommand));
  const avrsim::ReceivedLine& reply = console->lines().back();
  EXPECT_TRUE(reply.field("msg")) << reply.raw;
}

// Framing errors are answered without a sequence number (the host retransmits at once), and the
// board goes on answering the next line.
std::optional<avrsim::ReceivedLine> next_unnumbered_err(avrsim::WireConsole& console) {
  return console.wait_for(
      [](const avrsim::ReceivedLine& l) { return l.word() == "err" && !l.line.seq; }, 0.5);
}

TEST_F(Protocol, BadChecksumIsRefusedWithItsCode) {
  std::string line = avrsim::WireConsole::frame("INFO", 9);  // "N9 INFO*hh\n"
  const size_t star = line.find('*');
  line[star + 2] = line[star + 2] == '0' ? '1' : '0';  // one hex digit off
  console->send_raw(line);
  const auto err = next_unnumbered_err(*console);
  ASSERT_TRUE(err) << "no err for " << line << transcript();
  EXPECT_EQ(err->field("code"), std::to_string(static_cast<int>(proto::Error::kBadChecksum)));
  EXPECT_FALSE(console->wait_reply(9, 0.05)) << "a damaged line was executed";
  expect_ok("INFO");
}

TEST_F(Protocol, OverlongLineIsRefusedOnceAndForgotten) {
  console->send_raw("INFO " + std::string(3 * proto::kMaxCommandLine, 'x') + "\n");
  const auto err = next_unnumbered_err(*console);
  ASSERT_TRUE(err) << transcript();
  EXPECT_EQ(err->field("code"), std::to_string(static_cast<int>(proto::Error::kLineTooLong)));
  expect_ok("INFO");
  int errors = 0;
  for (const auto& l : console->lines()) errors += l.word() == "err";
  EXPECT_EQ(errors, 1) << "one overlong line, one error:\n" << transcript();
}

TEST_F(Protocol, RealtimeStatusByteAnswersAtOnce) {
  console->send_raw(std::string(1, proto::kRealtimeStatus));
  const auto status = console->wait_event("@status", 0.05);
  ASSERT_TRUE(status) << "no @status within 50 ms of '?':\n" << transcript();
  EXPECT_TRUE(status->field("state")) << status->raw;
  EXPECT_TRUE(status->field("pos")) << status->raw;
}

TEST_F(Protocol, RetransmittedSequenceNumberIsAnsweredNotExecutedTwice) {
  configure_stepper(2000, 20000);
  // The host did not see the reply and sends the very same line again.
  console->send_with_seq("MOVR steps=100", 77);
  const auto first = console->wait_reply(77, 0.5);
  ASSERT_TRUE(first && first->word() == "ok") << transcript();
  console->send_with_seq("MOVR steps=100", 77);
  const auto again = console->wait_reply(77, 0.5);
  ASSERT_TRUE(again) << "a retransmission must be answered:\n" << transcript();
  EXPECT_EQ(again->raw, first->raw) << "answered with the stored reply";
  expect_event("@done", 1.0);
  ASSERT_TRUE(run_until_still(0.3, 1.0));
  EXPECT_EQ(std::abs(steps.position_half_steps()), 100) << "half-steps on IN1..IN4";
  EXPECT_FALSE(console->wait_event("@done", 0.3)) << "moved twice:\n" << transcript();
  // A new number with the same text is a new command.
  console->send_with_seq("MOVR steps=100", 78);
  ASSERT_TRUE(console->wait_reply(78, 0.5)) << transcript();
  expect_event("@done", 1.0);
  run_until_still(0.2, 1.0);
  EXPECT_EQ(std::abs(steps.position_half_steps()), 200);
}

}  // namespace
}  // namespace simavr_test
