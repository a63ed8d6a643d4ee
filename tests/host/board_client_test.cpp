#include "board/board_client.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>
#include <vector>

#include "protocol/codes.h"

namespace {

// A scripted board behind a ByteStream: it frames and answers commands as PROTOCOL.md says
// (one reply each, the stored reply again for a repeated sequence number), with faults on request.
class FakeBoard : public serial::ByteStream {
 public:
  int drop_replies = 0;     // replies lost on the way to the host
  int corrupt_replies = 0;  // ok replies with one byte changed on the way
  int damage_commands = 0;  // commands that arrive damaged (answered err without seq)
  int nul_in_replies = 0;   // ok replies with a NUL byte added on the way
  std::vector<std::string> executed;

  void write(const std::string& bytes) override {
    for (char c : bytes) {
      if (reader_.feed(c) != proto::FeedResult::kLine) continue;
      const proto::Line& line = reader_.line();
      if (damage_commands > 0) {
        --damage_commands;
        emit(make_line("err", false, 0, "code=2 msg=bad_checksum"), true);
        continue;
      }
      if (line.has_seq && have_last_ && line.seq == last_seq_) {
        emit(last_reply_, true);
        continue;
      }
      const std::string verb(line.word, line.word_len);
      executed.push_back(verb);
      last_reply_ = verb == "FAIL"
                        ? make_line("err", line.has_seq, line.seq, "code=9 msg=out_of_range")
                        : make_line("ok", line.has_seq, line.seq, "verb=" + verb);
      have_last_ = line.has_seq;
      last_seq_ = line.seq;
      emit(last_reply_, true);
      if (verb == "MOVE") emit(make_line("@done", true, line.seq, "pos=30 deg=4.500"), false);
    }
  }

  std::string read(size_t max, int timeout_ms) override {
    if (output_.empty()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(std::min(timeout_ms, 2)));
      return "";
    }
    const std::string chunk = output_.substr(0, max);
    output_.erase(0, chunk.size());
    return chunk;
  }

  void emit(std::string line, bool is_reply) {
    if (is_reply && drop_replies > 0) {
      --drop_replies;
      return;
    }
    if (is_reply && corrupt_replies > 0 && line.compare(0, 2, "ok") == 0) {
      --corrupt_replies;
      line[1] ^= 0x04;
    }
    if (is_reply && nul_in_replies > 0 && line.compare(0, 2, "ok") == 0) {
      --nul_in_replies;
      line.insert(line.find("verb=") + 6, 1, '\0');  // the checksum was computed without it
    }
    output_ += line;
  }

  static std::string make_line(const char* word, bool has_seq, uint16_t seq,
                               const std::string& fields) {
    char buffer[proto::kMaxBoardLine];
    proto::LineWriter writer(buffer, sizeof buffer);
    writer.word(proto::FlashStr::of(word));
    if (has_seq) writer.seq(seq);
    writer.raw(fields.data(), static_cast<uint8_t>(fields.size()));
    return std::string(buffer, writer.finish());
  }

 private:
  proto::LineReaderWithBuffer<proto::kMaxCommandLine> reader_;
  std::string output_;
  std::string last_reply_;
  bool have_last_ = false;
  uint16_t last_seq_ = 0;
};

board::ClientOptions fast_options() {
  board::ClientOptions options;
  options.reply_timeout_ms = 30;
  options.retries = 3;
  options.first_seq = 100;
  return options;
}

TEST(BoardClient, SendsSequencedChecksummedCommandsAndReadsReplies) {
  FakeBoard fake;
  board::BoardClient client(fake, fast_options());
  const board::BoardLine reply = client.command("INFO");
  EXPECT_EQ(reply.word, "ok");
  EXPECT_EQ(reply.seq, 101);
  EXPECT_EQ(reply.get("verb"), "INFO");
  EXPECT_EQ(client.command("STATUS").seq, 102);
  EXPECT_EQ(client.retransmissions(), 0);
}

TEST(BoardClient, LostReplyIsRetransmittedButExecutedOnce) {
  FakeBoard fake;
  fake.drop_replies = 2;
  board::BoardClient client(fake, fast_options());
  EXPECT_EQ(client.command("MOVE deg=4.5").get("verb"), "MOVE");
  EXPECT_EQ(fake.executed.size(), 1u) << "the board must not run a retransmitted command twice";
  EXPECT_EQ(client.retransmissions(), 2);
  EXPECT_EQ(client.wait_event("@done", client.last_seq(), 100).get_milli("deg"), 4.5);
}

TEST(BoardClient, DamagedReplyAndDamagedCommandAreBothRecovered) {
  FakeBoard fake;
  fake.corrupt_replies = 1;
  fake.damage_commands = 1;
  int damaged_seen = 0;
  board::BoardClient client(fake, fast_options());
  client.on_damaged_line([&](const std::string&) { ++damaged_seen; });
  EXPECT_EQ(client.command("HOME").get("verb"), "HOME");
  EXPECT_EQ(fake.executed.size(), 1u);
  EXPECT_EQ(damaged_seen, 1);
  EXPECT_EQ(client.retransmissions(), 2);
}

// A damaged reply proves the board answers: more of them than `retries` allows for silence are
// still recovered (a 1 % noisy cable damages most long replies), but not without end.
TEST(BoardClient, DamagedRepliesGetTheirOwnLargerBudget) {
  FakeBoard fake;
  fake.corrupt_replies = 8;
  board::ClientOptions options = fast_options();
  options.damaged_retries = 10;
  board::BoardClient client(fake, options);
  EXPECT_EQ(client.command("STATUS").get("verb"), "STATUS");
  EXPECT_EQ(fake.executed.size(), 1u);
  EXPECT_EQ(client.retransmissions(), 8);

  fake.corrupt_replies = 100;
  EXPECT_THROW(client.command("INFO"), board::ProtocolError);
  EXPECT_EQ(client.retransmissions(), 8 + 10);
}

TEST(BoardClient, ErrorReplyBecomesBoardErrorWithItsCode) {
  FakeBoard fake;
  board::BoardClient client(fake, fast_options());
  try {
    client.command("FAIL");
    FAIL() << "an err reply must throw";
  } catch (const board::BoardError& e) {
    EXPECT_EQ(e.code(), 9);
    EXPECT_NE(std::string(e.what()).find("out_of_range"), std::string::npos);
  }
}

// out_of_range cannot be damage on the wire (a damaged line fails its checksum): the command is
// not sent again, and the message names the command and says what was wrong.
TEST(BoardClient, OutOfRangeIsNotSentAgainAndSaysSo) {
  FakeBoard fake;
  int damaged_seen = 0;
  board::BoardClient client(fake, fast_options());
  client.on_damaged_line([&](const std::string&) { ++damaged_seen; });
  try {
    client.command("FAIL deg=99999999");
    FAIL() << "an err reply must throw";
  } catch (const board::BoardError& e) {
    EXPECT_EQ(e.code(), static_cast<int>(proto::Error::kOutOfRange));
    const std::string what = e.what();
    EXPECT_NE(what.find("'FAIL deg=99999999'"), std::string::npos) << what;
    EXPECT_NE(what.find("out of range"), std::string::npos) << what;
  }
  EXPECT_EQ(fake.executed.size(), 1u);
  EXPECT_EQ(client.retransmissions(), 0);
  EXPECT_EQ(damaged_seen, 0);
  // The next command is a new one, answered normally.
  EXPECT_EQ(client.command("STATUS").get("verb"), "STATUS");
  EXPECT_EQ(fake.executed.size(), 2u);
  EXPECT_EQ(client.retransmissions(), 0);
}

// A reply with a NUL byte in it is damaged, not a reply with the NUL left out: the client does
// not take it, sends the command again and gets the stored reply (executed once).
TEST(BoardClient, ReplyWithANulByteIsRefusedAsDamaged) {
  FakeBoard fake;
  fake.nul_in_replies = 1;
  std::vector<std::string> damaged;
  board::BoardClient client(fake, fast_options());
  client.on_damaged_line([&](const std::string& raw) { damaged.push_back(raw); });
  const board::BoardLine reply = client.command("INFO");
  EXPECT_EQ(reply.get("verb"), "INFO");
  EXPECT_EQ(reply.raw.find('\0'), std::string::npos);
  EXPECT_EQ(fake.executed.size(), 1u);
  EXPECT_EQ(client.retransmissions(), 1);
  ASSERT_EQ(damaged.size(), 1u);
  EXPECT_NE(damaged[0].find('\0'), std::string::npos);
}

TEST(BoardClient, SilentBoardGivesProtocolErrorAfterEveryRetry) {
  FakeBoard fake;
  fake.drop_replies = 100;
  board::BoardClient client(fake, fast_options());
  EXPECT_THROW(client.command("INFO"), board::ProtocolError);
  EXPECT_EQ(client.retransmissions(), 3);
}

TEST(BoardClient, RejectsCommandsThatCannotBeFramed) {
  FakeBoard fake;
  board::BoardClient client(fake, fast_options());
  EXPECT_THROW(client.command(""), std::invalid_argument);
  EXPECT_THROW(client.command("MOVE deg=1*2"), std::invalid_argument);
  EXPECT_THROW(client.command("STATUS?"), std::invalid_argument);
  EXPECT_THROW(client.command("MOVE deg=1!"), std::invalid_argument);
  EXPECT_THROW(client.command("SET pos_ms=~100"), std::invalid_argument);   // resume
  EXPECT_THROW(client.command("SET pos_ms=1\x18"), std::invalid_argument);  // Ctrl-X: reset
  EXPECT_THROW(client.command(std::string(65, 'A')), std::invalid_argument);
  EXPECT_TRUE(fake.executed.empty());
}

TEST(BoardClient, BootBannerWithAnotherProtocolVersionIsRefused) {
  FakeBoard fake;
  board::BoardClient client(fake, fast_options());
  fake.emit(FakeBoard::make_line("@boot", false, 0, "proto=9 fw=9.0.0"), false);
  try {
    client.wait_for_boot(100);
    FAIL() << "a protocol mismatch must be refused";
  } catch (const board::ProtocolError& e) {
    EXPECT_NE(std::string(e.what()).find("--target flash"), std::string::npos);
  }
}

TEST(BoardClient, EventsWaitInOrderAndAnAlarmInterruptsAWait) {
  FakeBoard fake;
  board::BoardClient client(fake, fast_options());
  fake.emit(FakeBoard::make_line("@pos", false, 0, "pos=1"), false);
  fake.emit(FakeBoard::make_line("@alarm", false, 0, "code=1 msg=estop"), false);
  EXPECT_THROW(client.wait_event("@done", std::nullopt, 50), board::BoardError);
  const auto first = client.next_event(10);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->word, "@pos");
  EXPECT_FALSE(client.next_event(10));
}

}  // namespace
