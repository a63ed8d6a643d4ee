#include "sim/simulator_pty.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace sim {
namespace {

[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error(what + ": " + std::strerror(errno));
}

void make_raw(int fd) {
  termios tio{};
  if (tcgetattr(fd, &tio) != 0) fail("tcgetattr on the pseudo-terminal");
  cfmakeraw(&tio);
  cfsetspeed(&tio, B115200);
  if (tcsetattr(fd, TCSANOW, &tio) != 0) fail("tcsetattr on the pseudo-terminal");
}

}  // namespace

PtyMaster::PtyMaster(const std::string& link_path) : link_(link_path) {
  if (!link_.empty()) {
    struct stat st {};
    if (lstat(link_.c_str(), &st) == 0 && !S_ISLNK(st.st_mode)) {
      throw std::runtime_error("--link " + link_ +
                               " exists and is not a symbolic link: not replacing it");
    }
  }
  plug();
}

PtyMaster::~PtyMaster() {
  unplug();
}

void PtyMaster::plug() {
  if (master_ >= 0) return;
  master_ = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (master_ < 0) fail("posix_openpt");
  char name[128];
  if (grantpt(master_) != 0 || unlockpt(master_) != 0 ||
      ptsname_r(master_, name, sizeof name) != 0) {
    const int saved = errno;
    ::close(master_);
    master_ = -1;
    errno = saved;
    fail("setting up the pseudo-terminal");
  }
  device_ = name;
  // Opened once to make it raw (the setting stays with the pty) and closed again: from then on
  // the master sees a hang-up whenever no client has the device open.
  const int slave = ::open(name, O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (slave < 0) fail("opening " + device_);
  make_raw(slave);
  ::close(slave);
  client_ = false;
  update_link();
}

void PtyMaster::unplug() {
  if (master_ < 0) return;
  ::close(master_);
  master_ = -1;
  client_ = false;
  device_.clear();
  if (!link_.empty()) ::unlink(link_.c_str());
}

// Points the link at the current device in one step (a new link renamed over the old one).
void PtyMaster::update_link() {
  if (link_.empty()) return;
  const std::string temp = link_ + ".new";
  ::unlink(temp.c_str());
  if (::symlink(device_.c_str(), temp.c_str()) != 0) fail("creating the link " + temp);
  if (::rename(temp.c_str(), link_.c_str()) != 0) fail("moving the link to " + link_);
}

bool PtyMaster::poll_client() {
  if (master_ < 0) return false;
  pollfd pfd{master_, POLLIN, 0};
  const bool open_now = ::poll(&pfd, 1, 0) >= 0 && (pfd.revents & POLLHUP) == 0;
  const bool connected = open_now && !client_;
  client_ = open_now;
  return connected;
}

bool PtyMaster::wait_readable(int timeout_ms) {
  if (master_ >= 0 && client_) {
    pollfd pfd{master_, POLLIN, 0};
    if (::poll(&pfd, 1, timeout_ms) <= 0) return false;
    if ((pfd.revents & POLLIN) != 0) return true;
    client_ = false;  // a hang-up: the client closed the device; the next open is a connection
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms));
  return false;
}

std::string PtyMaster::read_available() {
  std::string bytes;
  if (master_ < 0 || !client_) return bytes;  // a new client's bytes wait for its connection
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(master_, buffer, sizeof buffer);
    if (n > 0) {
      bytes.append(buffer, static_cast<size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EIO)
      fail("reading " + device_);
    return bytes;
  }
}

size_t PtyMaster::write(const std::string& bytes) {
  if (master_ < 0 || !client_) return bytes.size();
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(master_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<size_t>(n);
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EIO) {
      fail("writing " + device_);
    } else {
      break;
    }
  }
  return bytes.size() - done;
}

}  // namespace sim
