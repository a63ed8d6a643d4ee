#include "serial/pty_port.h"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace serial {
namespace {

speed_t termios_speed(int baud) {
  switch (baud) {
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    default:
      throw SerialError("unsupported baud rate " + std::to_string(baud));
  }
}

}  // namespace

bool is_pseudo_terminal(const std::string& name) {
  std::error_code ec;
  const std::filesystem::path target = std::filesystem::canonical(name, ec);
  return !ec && target.parent_path() == "/dev/pts";
}

PtyPort::PtyPort(const std::string& name, int baud) : name_(name) {
  fd_ = ::open(name.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (fd_ < 0) throw SerialError("cannot open serial port " + name + ": " + std::strerror(errno));
  termios tio{};
  if (tcgetattr(fd_, &tio) != 0) {
    ::close(fd_);
    throw SerialError("serial port " + name + " is not a terminal: " + std::strerror(errno));
  }
  cfmakeraw(&tio);
  cfsetspeed(&tio, termios_speed(baud));
  tio.c_cflag |= CLOCAL | CREAD;
  tcsetattr(fd_, TCSANOW, &tio);
}

PtyPort::~PtyPort() {
  if (fd_ >= 0) ::close(fd_);
}

void PtyPort::write(const std::string& bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      if (errno == EIO) throw PortVanished("serial port " + name_ + " is gone");
      throw SerialError("cannot write to serial port " + name_ + ": " + std::strerror(errno));
    }
    done += static_cast<size_t>(n);
  }
}

std::string PtyPort::read(size_t max, int timeout_ms) {
  pollfd pfd{fd_, POLLIN, 0};
  const int ready = ::poll(&pfd, 1, timeout_ms);
  if (ready < 0 && errno != EINTR)
    throw SerialError("cannot wait on serial port " + name_ + ": " + std::strerror(errno));
  if (ready <= 0) return "";
  // A pty whose other end closed reports POLLHUP and reads fail with EIO: the simulator has gone.
  std::string buffer(max, '\0');
  const ssize_t n = ::read(fd_, buffer.data(), max);
  if (n == 0 || (n < 0 && (errno == EIO || (pfd.revents & POLLHUP)))) {
    throw PortVanished("serial port " + name_ + " is gone");
  }
  if (n < 0)
    throw SerialError("cannot read from serial port " + name_ + ": " + std::strerror(errno));
  buffer.resize(static_cast<size_t>(n));
  return buffer;
}

std::unique_ptr<ByteStream> open_port(const std::string& name, int baud) {
  if (is_pseudo_terminal(name)) return std::make_unique<PtyPort>(name, baud);
  return std::make_unique<SerialPort>(name, baud);
}

}  // namespace serial
