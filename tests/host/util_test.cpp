// The host's defences against what comes from outside: printable text, bounded JSON and file
// reads, the stop request that wakes every wait and ends a child program, a full disk told.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "util/disk_space.h"
#include "util/json_input.h"
#include "util/printable.h"
#include "util/process.h"
#include "util/stop_signal.h"
#include "util/text_file.h"

namespace {
namespace fs = std::filesystem;
using namespace std::chrono_literals;

TEST(Printable, ControlCharactersAndBrokenUtf8AreEscapedAndGoodUtf8Kept) {
  EXPECT_EQ(util::printable("plain text"), "plain text");
  EXPECT_EQ(util::printable("a\nb\r\tc\\"), R"(a\nb\r\tc\\)");
  EXPECT_EQ(util::printable("\x1b[2Jclear"), R"(\x1B[2Jclear)");
  EXPECT_EQ(util::printable(std::string("nul\0byte", 8)), R"(nul\x00byte)");
  EXPECT_EQ(util::printable("\x7f"), R"(\x7F)");
  EXPECT_EQ(util::printable("caf\xC3\xA9 25\xC2\xB0"), "caf\xC3\xA9 25\xC2\xB0");
  EXPECT_EQ(util::printable("\xC2\x9B"
                            "31m"),
            R"(\u{9B}31m)");                                      // C1 CSI
  EXPECT_EQ(util::printable("\xC3"), R"(\xC3)");                  // cut sequence
  EXPECT_EQ(util::printable("\xC0\xAF"), R"(\xC0\xAF)");          // overlong '/'
  EXPECT_EQ(util::printable("\xED\xA0\x80"), R"(\xED\xA0\x80)");  // a surrogate
  EXPECT_EQ(util::printable(std::string(500, 'x'), 10), "xxxxxxxxxx...(490 more bytes)");
  EXPECT_EQ(util::printable_lines("log line\n\x1b[31mred\n"), "log line\n\\x1B[31mred\n");
}

TEST(JsonInput, NestingAndSizeAreBoundedAndBadTextNamed) {
  EXPECT_EQ(util::parse_json(R"({"a":[1,2,{"b":null}]})", 100)["a"][1], 2);
  std::string deep_ok(63, '[');
  deep_ok += std::string(63, ']');
  EXPECT_NO_THROW(util::parse_json(deep_ok, 1000));
  for (const size_t levels : {65u, 100000u}) {
    const std::string deep = std::string(levels, '[') + std::string(levels, ']');
    try {
      util::parse_json(deep, 1u << 20);
      ADD_FAILURE() << levels << " levels parsed";
    } catch (const util::JsonInputError& e) {
      EXPECT_NE(std::string(e.what()).find("nested deeper than 64"), std::string::npos);
    }
  }
  EXPECT_THROW(util::parse_json("[1, 2", 100), util::JsonInputError);
  EXPECT_THROW(util::parse_json(std::string(101, ' '), 100), util::JsonInputError);
}

TEST(TextFile, ReadsAreBoundedAndOnlyOfRegularFiles) {
  const fs::path dir = fs::temp_directory_path() / ("util_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "small") << "hello";
  EXPECT_EQ(util::read_text(dir / "small"), "hello");
  EXPECT_THROW(util::read_text(dir / "small", 4), std::runtime_error);
  EXPECT_THROW(util::read_text(dir / "missing"), std::runtime_error);
  EXPECT_THROW(util::read_text(dir), std::runtime_error);
  fs::create_symlink("/dev/zero", dir / "zero");
  try {
    util::read_text(dir / "zero");
    ADD_FAILURE() << "/dev/zero was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos);
  }
  fs::remove_all(dir);
}

TEST(StopSignal, ARequestWakesTheStopFdAndAClearResetsIt) {
  const util::StopSignals signals;
  EXPECT_FALSE(util::stop_requested());
  util::request_stop();
  util::request_stop();
  EXPECT_TRUE(util::stop_requested());
  EXPECT_THROW(util::throw_if_stopped(), util::Interrupted);
  char byte = 0;
  EXPECT_EQ(read(util::stop_fd(), &byte, 1), 1);
  util::clear_stop();
  EXPECT_FALSE(util::stop_requested());
  EXPECT_EQ(read(util::stop_fd(), &byte, 1), -1) << "drained";
}

TEST(StopSignal, SigintBecomesARequestWhileHandlersAreInstalled) {
  {
    const util::StopSignals signals;
    const util::StopSignals nested;
    EXPECT_EQ(raise(SIGINT), 0);  // would end the test binary without the handler
    EXPECT_TRUE(util::stop_requested());
  }
  util::clear_stop();
}

TEST(StopSignal, AStopEndsAChildProgramAndThrows) {
  const util::StopSignals signals;
  std::thread ctrl_c([] {
    std::this_thread::sleep_for(200ms);
    util::request_stop();
  });
  const auto start = std::chrono::steady_clock::now();
  EXPECT_THROW(util::run_process({"sleep", "30"}), util::Interrupted);
  EXPECT_LT(std::chrono::steady_clock::now() - start, 6s);
  ctrl_c.join();
  util::clear_stop();
  const auto echo = util::run_process({"echo", "still runs"});
  ASSERT_TRUE(echo);
  EXPECT_EQ(echo->exit_code, 0);
  EXPECT_EQ(echo->output, "still runs\n");
}

TEST(DiskSpace, FreeBytesAreReadAndAFullDiskNamed) {
  const std::optional<uint64_t> free = util::free_bytes(fs::temp_directory_path() / "not/yet");
  ASSERT_TRUE(free);
  EXPECT_GT(*free, 0u);
  if (*free >= util::kLowDiskBytes) {
    EXPECT_FALSE(util::disk_full_note(fs::temp_directory_path()));
  }
}

}  // namespace
