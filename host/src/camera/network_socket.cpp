#include "camera/network_socket.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>

namespace camera::net {
namespace {

using Kind = NetError::Kind;
using Clock = std::chrono::steady_clock;

[[noreturn]] void fail_errno(const std::string& what, int err) {
  const Kind kind = err == ECONNREFUSED                   ? Kind::kRefused
                    : (err == ECONNRESET || err == EPIPE) ? Kind::kReset
                    : err == ETIMEDOUT                    ? Kind::kTimeout
                                                          : Kind::kOther;
  throw NetError(kind, what + ": " + std::strerror(err));
}

// Polls fd for `events` (and stop_fd for input); false on timeout.
bool wait_for(int fd, short events, int stop_fd, uint32_t timeout_ms) {
  pollfd fds[2] = {{fd, events, 0}, {stop_fd, POLLIN, 0}};
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  for (;;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    const int r =
        poll(fds, stop_fd >= 0 ? 2 : 1, static_cast<int>(std::max<int64_t>(0, left.count())));
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) fail_errno("poll", errno);
    if (stop_fd >= 0 && fds[1].revents) throw NetError(Kind::kStopped, "stopped");
    return r > 0;
  }
}

}  // namespace

Socket& Socket::operator=(Socket&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.release();
  }
  return *this;
}

Socket::~Socket() {
  if (fd_ >= 0) ::close(fd_);
}

int Socket::release() {
  const int fd = fd_;
  fd_ = -1;
  return fd;
}

void Socket::reset() {
  if (fd_ < 0) return;
  const linger l{1, 0};
  setsockopt(fd_, SOL_SOCKET, SO_LINGER, &l, sizeof l);
  ::close(release());
}

Socket connect_tcp(const std::string& host, uint16_t port, uint32_t timeout_ms, int stop_fd) {
  const std::string where = host + ":" + std::to_string(port);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (const int r = getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found)) {
    throw NetError(Kind::kOther, where + ": " + gai_strerror(r));
  }
  int last_error = ECONNREFUSED;
  for (addrinfo* a = found; a; a = a->ai_next) {
    Socket s(::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC | SOCK_NONBLOCK, a->ai_protocol));
    if (!s.valid()) {
      last_error = errno;
      continue;
    }
    if (::connect(s.fd(), a->ai_addr, a->ai_addrlen) != 0 && errno != EINPROGRESS) {
      last_error = errno;
      continue;
    }
    bool connected = false;
    try {
      connected = wait_for(s.fd(), POLLOUT, stop_fd, timeout_ms);
    } catch (const NetError&) {
      freeaddrinfo(found);
      throw;
    }
    if (!connected) {
      freeaddrinfo(found);
      throw NetError(Kind::kTimeout,
                     where + ": no connection within " + std::to_string(timeout_ms) + " ms");
    }
    int err = 0;
    socklen_t len = sizeof err;
    getsockopt(s.fd(), SOL_SOCKET, SO_ERROR, &err, &len);
    if (err != 0) {
      last_error = err;
      continue;
    }
    const int one = 1;
    setsockopt(s.fd(), IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    freeaddrinfo(found);
    return s;
  }
  freeaddrinfo(found);
  fail_errno(where, last_error);
}

Socket listen_tcp(const std::string& bind_address, uint16_t port) {
  const std::string where = bind_address + ":" + std::to_string(port);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE | AI_NUMERICHOST;
  addrinfo* found = nullptr;
  if (const int r =
          getaddrinfo(bind_address.c_str(), std::to_string(port).c_str(), &hints, &found)) {
    throw NetError(Kind::kOther, "listen on " + where + ": " + gai_strerror(r));
  }
  Socket s(::socket(found->ai_family, found->ai_socktype | SOCK_CLOEXEC, found->ai_protocol));
  const int one = 1;
  if (s.valid()) setsockopt(s.fd(), SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  const bool ok = s.valid() && ::bind(s.fd(), found->ai_addr, found->ai_addrlen) == 0 &&
                  ::listen(s.fd(), 16) == 0;
  const int err = errno;
  freeaddrinfo(found);
  if (!ok) fail_errno("listen on " + where, err);
  return s;
}

bool is_loopback_address(const std::string& address) {
  in_addr v4{};
  if (inet_pton(AF_INET, address.c_str(), &v4) == 1) return (ntohl(v4.s_addr) >> 24) == 127;
  in6_addr v6{};
  return inet_pton(AF_INET6, address.c_str(), &v6) == 1 && IN6_IS_ADDR_LOOPBACK(&v6);
}

uint16_t local_port(const Socket& socket) {
  sockaddr_storage addr{};
  socklen_t len = sizeof addr;
  if (getsockname(socket.fd(), reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
    fail_errno("getsockname", errno);
  }
  if (addr.ss_family == AF_INET6) return ntohs(reinterpret_cast<sockaddr_in6*>(&addr)->sin6_port);
  return ntohs(reinterpret_cast<sockaddr_in*>(&addr)->sin_port);
}

size_t Reader::fill(uint32_t timeout_ms) {
  bool deadline_first = false;  // the deadline comes before this read's own timeout
  if (deadline_ != Deadline::max()) {
    const auto now = Clock::now();
    if (now >= deadline_) throw NetError(Kind::kDeadline, "the deadline passed");
    const int64_t left = std::chrono::ceil<std::chrono::milliseconds>(deadline_ - now).count();
    if (left <= static_cast<int64_t>(timeout_ms)) {
      timeout_ms = static_cast<uint32_t>(left);
      deadline_first = true;
    }
  }
  if (!wait_for(fd_, POLLIN, stop_fd_, timeout_ms)) {
    if (deadline_first) throw NetError(Kind::kDeadline, "the deadline passed");
    throw NetError(Kind::kTimeout, "no data within " + std::to_string(timeout_ms) + " ms");
  }
  uint8_t chunk[65536];
  for (;;) {
    const ssize_t n = ::recv(fd_, chunk, sizeof chunk, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail_errno("receive", errno);
    if (n == 0) throw NetError(Kind::kClosed, "the peer closed the connection");
    buffer_.insert(buffer_.end(), chunk, chunk + n);
    return static_cast<size_t>(n);
  }
}

std::string Reader::line(size_t max_bytes, uint32_t timeout_ms) {
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  size_t scanned = start_;
  for (;;) {
    const auto newline = std::find(buffer_.begin() + scanned, buffer_.end(), '\n');
    if (newline != buffer_.end()) {
      const size_t end = static_cast<size_t>(newline - buffer_.begin());
      if (end + 1 - start_ > max_bytes) break;
      std::string out(buffer_.begin() + start_, newline);
      start_ = end + 1;
      if (!out.empty() && out.back() == '\r') out.pop_back();
      return out;
    }
    scanned = buffer_.size();
    if (scanned - start_ >= max_bytes) break;
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    try {
      fill(static_cast<uint32_t>(std::max<int64_t>(0, left.count())));
    } catch (const NetError& e) {
      if (e.kind() == Kind::kTimeout) {
        throw NetError(Kind::kTimeout,
                       "no complete line within " + std::to_string(timeout_ms) + " ms");
      }
      if (e.kind() == Kind::kClosed && buffer_.size() > start_) {
        throw NetError(Kind::kClosed, "the peer closed the connection inside a line");
      }
      throw;
    }
  }
  throw NetError(Kind::kTooLong, "line longer than " + std::to_string(max_bytes) + " bytes");
}

std::vector<uint8_t> Reader::bytes(size_t n, uint32_t pause_timeout_ms) {
  while (buffer_.size() - start_ < n) fill(pause_timeout_ms);
  std::vector<uint8_t> out(buffer_.begin() + start_, buffer_.begin() + start_ + n);
  buffer_.erase(buffer_.begin(), buffer_.begin() + start_ + n);
  start_ = 0;
  return out;
}

bool Reader::wait_readable(uint32_t timeout_ms) {
  return buffer_.size() > start_ || wait_for(fd_, POLLIN, stop_fd_, timeout_ms);
}

void write_all(int fd, const void* data, size_t n, uint32_t timeout_ms, int stop_fd) {
  const auto* p = static_cast<const uint8_t*>(data);
  while (n > 0) {
    if (!wait_for(fd, POLLOUT, stop_fd, timeout_ms)) {
      throw NetError(Kind::kTimeout, "peer took no data for " + std::to_string(timeout_ms) + " ms");
    }
    const ssize_t w = ::send(fd, p, n, MSG_NOSIGNAL | MSG_DONTWAIT);
    if (w < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (w < 0) fail_errno("send", errno);
    p += w;
    n -= static_cast<size_t>(w);
  }
}

}  // namespace camera::net
