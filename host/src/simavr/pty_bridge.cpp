#include "simavr/pty_bridge.h"

#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <stdexcept>

namespace avrsim {
namespace {

constexpr size_t kMaxWaiting = 1 << 20;

[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error(what + ": " + strerror(errno));
}

}  // namespace

PtyBridge::PtyBridge(SimulatedBoard& board, const std::string& link_path) : board_(board) {
  master_ = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (master_ < 0) fail("posix_openpt");
  char name[128];
  if (grantpt(master_) != 0 || unlockpt(master_) != 0 ||
      ptsname_r(master_, name, sizeof name) != 0) {
    const std::string error = strerror(errno);
    close(master_);
    throw std::runtime_error("cannot set up the pseudo-terminal: " + error);
  }
  device_ = name;
  slave_ = open(name, O_RDWR | O_NOCTTY);
  termios raw{};
  if (slave_ < 0 || tcgetattr(slave_, &raw) != 0) {
    const std::string error = strerror(errno);
    if (slave_ >= 0) close(slave_);
    close(master_);
    throw std::runtime_error("cannot open " + device_ + ": " + error);
  }
  cfmakeraw(&raw);
  cfsetspeed(&raw, B115200);
  tcsetattr(slave_, TCSANOW, &raw);

  if (!link_path.empty()) {
    struct stat existing {};
    if (lstat(link_path.c_str(), &existing) == 0) {
      if (!S_ISLNK(existing.st_mode)) {
        close(slave_);
        close(master_);
        throw std::runtime_error("'" + link_path + "' exists and is not a symbolic link");
      }
      unlink(link_path.c_str());
    }
    if (symlink(device_.c_str(), link_path.c_str()) != 0) {
      const std::string error = strerror(errno);
      close(slave_);
      close(master_);
      throw std::runtime_error("cannot link '" + link_path + "' to " + device_ + ": " + error);
    }
    link_ = link_path;
  }
  board_.on_uart_output([outbox = outbox_](uint64_t, uint8_t byte) {
    if (outbox->bytes.size() >= kMaxWaiting) {
      ++outbox->dropped;
      return;
    }
    outbox->bytes.push_back(static_cast<char>(byte));
  });
}

PtyBridge::~PtyBridge() {
  if (!link_.empty()) unlink(link_.c_str());
  close(slave_);
  close(master_);
}

void PtyBridge::pump() {
  char buffer[512];
  for (;;) {
    const ssize_t n = read(master_, buffer, sizeof buffer);
    if (n <= 0) break;  // EAGAIN: nothing waiting
    board_.uart_send(std::string_view(buffer, static_cast<size_t>(n)));
  }
  std::string& out = outbox_->bytes;
  while (!out.empty()) {
    const ssize_t n = write(master_, out.data(), out.size());
    if (n <= 0) break;  // the client's buffer is full: keep the rest for the next pump
    out.erase(0, static_cast<size_t>(n));
  }
}

}  // namespace avrsim
