#include "serial/pty_port.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <string>

namespace {

// A pseudo-terminal pair: the test holds the master, SerialPort opens the slave like a USB port.
struct Pty {
  int master = -1;
  std::string slave;
  Pty() {
    master = posix_openpt(O_RDWR | O_NOCTTY);
    if (master >= 0 && grantpt(master) == 0 && unlockpt(master) == 0) slave = ptsname(master);
  }
  ~Pty() {
    if (master >= 0) close(master);
  }
};

TEST(SerialPort, TalksBothWaysThroughAPseudoTerminal) {
  Pty pty;
  ASSERT_FALSE(pty.slave.empty());
  ASSERT_TRUE(serial::is_pseudo_terminal(pty.slave));
  std::unique_ptr<serial::ByteStream> stream = serial::open_port(pty.slave, 115200);
  serial::ByteStream& port = *stream;
  port.write("N1 INFO*77\n");
  char buffer[64];
  const ssize_t n = read(pty.master, buffer, sizeof buffer);
  ASSERT_GT(n, 0);
  EXPECT_EQ(std::string(buffer, static_cast<size_t>(n)), "N1 INFO*77\n");

  ASSERT_EQ(::write(pty.master, "ok\n", 3), 3);
  EXPECT_EQ(port.read(64, 1000), "ok\n");
  EXPECT_EQ(port.read(64, 20), "") << "a read with nothing to read times out empty";

  close(pty.master);
  pty.master = -1;
  EXPECT_THROW(port.read(64, 100), serial::PortVanished)
      << "the simulator going away is a vanished port";
}

TEST(SerialPort, MissingPortIsAClearError) {
  try {
    serial::open_port("/dev/does-not-exist-scanner", 115200);
    FAIL() << "opening a missing port must throw";
  } catch (const serial::SerialError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/does-not-exist-scanner"), std::string::npos);
  }
}

TEST(SerialPort, RecognisesTheUsbIdsOfLikelyBoards) {
  serial::PortInfo uno{"/dev/ttyACM0", "", 0x2341, 0x0043, "", "", ""};
  serial::PortInfo ch340{"/dev/ttyUSB0", "", 0x1a86, 0x7523, "", "", ""};
  serial::PortInfo mouse{"/dev/ttyUSB1", "", 0x046d, 0xc077, "", "", ""};
  serial::PortInfo builtin{"/dev/ttyS0", "", std::nullopt, std::nullopt, "", "", ""};
  EXPECT_TRUE(serial::is_likely_board(uno));
  EXPECT_TRUE(serial::is_likely_board(ch340));
  EXPECT_FALSE(serial::is_likely_board(mouse));
  EXPECT_FALSE(serial::is_likely_board(builtin));
}

}  // namespace
