// The real turntable.elf behind a real pseudo-terminal (PtyBridge), reached the way scanhost
// reaches a board: serial::PtyPort (termios, raw 8N1) and board::BoardClient, by a stable link.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <string>
#include <thread>

#include "board/board_client.h"
#include "board_fixture.h"
#include "serial/pty_port.h"
#include "simavr/pty_bridge.h"

namespace simavr_test {
namespace {

// The board and its bridge on their own thread, as turntable-simavr runs them.
class BoardThread {
 public:
  BoardThread(const std::string& elf, const std::string& link)
      : board_(elf), bridge_(board_, link) {
    thread_ = std::thread([this] {
      while (!stop_) {
        bridge_.pump();
        if (!board_.run_for(avrsim::kCpuHz / 1000)) break;
      }
    });
  }
  ~BoardThread() {
    stop_ = true;
    thread_.join();
  }
  const avrsim::PtyBridge& bridge() const { return bridge_; }

 private:
  avrsim::SimulatedBoard board_;
  avrsim::PtyBridge bridge_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

TEST(PtyBridge, ScanhostsClientTalksToTheFirmwareThroughTheLink) {
  const std::string elf = firmware_elf();
  if (elf.empty() || !std::ifstream(elf).good()) GTEST_SKIP() << "turntable.elf not built: " << elf;
  char dir_template[] = "/tmp/simavr-pty-XXXXXX";
  ASSERT_NE(mkdtemp(dir_template), nullptr);
  const std::string link = std::string(dir_template) + "/turntable";
  {
    BoardThread board(elf, link);
    struct stat link_info {};
    ASSERT_EQ(lstat(link.c_str(), &link_info), 0);
    EXPECT_TRUE(S_ISLNK(link_info.st_mode));
    EXPECT_TRUE(serial::is_pseudo_terminal(link)) << board.bridge().device();

    serial::PtyPort port(link, 115200);
    board::BoardClient client(port);
    const board::BoardLine banner = client.wait_for_boot(2000);
    EXPECT_EQ(banner.get_int("proto"), proto::kProtocolVersion);
    const board::BoardLine info = client.command("INFO");
    EXPECT_EQ(info.word, "ok");
    EXPECT_EQ(info.seq, client.last_seq());
    EXPECT_EQ(info.get("fw"), banner.get("fw"));
    EXPECT_EQ(client.retransmissions(), 0);
    EXPECT_THROW(client.command("FROBNICATE"), board::BoardError);
  }
  // The bridge removes its link when it goes.
  struct stat gone {};
  EXPECT_NE(lstat(link.c_str(), &gone), 0);
  rmdir(dir_template);
}

TEST(PtyBridge, RefusesToReplaceAFileThatIsNotALink) {
  const std::string elf = firmware_elf();
  if (elf.empty() || !std::ifstream(elf).good()) GTEST_SKIP() << "turntable.elf not built: " << elf;
  char dir_template[] = "/tmp/simavr-pty-XXXXXX";
  ASSERT_NE(mkdtemp(dir_template), nullptr);
  const std::string path = std::string(dir_template) + "/precious";
  std::ofstream(path) << "data";
  avrsim::SimulatedBoard board(elf);
  EXPECT_THROW(avrsim::PtyBridge(board, path), std::runtime_error);
  std::string kept;
  std::ifstream(path) >> kept;
  EXPECT_EQ(kept, "data");
  unlink(path.c_str());
  rmdir(dir_template);
}

}  // namespace
}  // namespace simavr_test
