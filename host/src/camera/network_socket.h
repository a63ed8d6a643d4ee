// TCP plumbing of the network camera protocol (protocol/CAMERA.md), shared by the client
// (camera/network_camera.h) and the simulator's server (sim/camera_server.h): connect, listen,
// and line and byte reads with timeouts. Written on POSIX sockets and poll(2) because the
// project's libraries include no networking library, and the protocol needs only this much.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace camera::net {

// A socket operation failed; `kind` says how, so that each end can answer it properly.
class NetError : public std::runtime_error {
 public:
  enum class Kind { kTimeout, kDeadline, kClosed, kReset, kRefused, kTooLong, kStopped, kOther };
  NetError(Kind kind, const std::string& what) : std::runtime_error(what), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

// An owned file descriptor, closed on destruction.
class Socket {
 public:
  Socket() = default;
  explicit Socket(int fd) : fd_(fd) {}
  Socket(Socket&& other) noexcept : fd_(other.release()) {}
  Socket& operator=(Socket&& other) noexcept;
  Socket(const Socket&) = delete;
  Socket& operator=(const Socket&) = delete;
  ~Socket();
  int fd() const { return fd_; }
  bool valid() const { return fd_ >= 0; }
  int release();
  // Closes with a TCP reset instead of an orderly shutdown (SO_LINGER 0).
  void reset();

 private:
  int fd_ = -1;
};

// Connects to host:port (a name or a numeric address) within timeout_ms. Throws NetError
// (kRefused when nothing listens there, kTimeout, kOther with the resolver's message, kStopped
// when stop_fd turns readable).
Socket connect_tcp(const std::string& host, uint16_t port, uint32_t timeout_ms, int stop_fd = -1);

// A listening socket on bind_address:port (port 0: any free port). Throws NetError.
Socket listen_tcp(const std::string& bind_address, uint16_t port);

// True for 127.0.0.0/8 and ::1, the addresses only this machine can reach.
bool is_loopback_address(const std::string& address);

// The local port a socket is bound to.
uint16_t local_port(const Socket& socket);

// Reads until waiting for the next byte takes longer than the timeout or the peer is done.
// Every read below polls `fd` together with `stop_fd` (when >= 0); a readable stop_fd throws
// NetError kStopped. A deadline, when set, bounds every read on top of its own timeout, so that
// a peer trickling one byte at a time cannot stretch a reply without end.
class Reader {
 public:
  using Deadline = std::chrono::steady_clock::time_point;
  explicit Reader(int fd, int stop_fd = -1, Deadline deadline = Deadline::max())
      : fd_(fd), stop_fd_(stop_fd), deadline_(deadline) {}
  // One line without its '\n', at most max_bytes long including the newline, arriving within
  // timeout_ms. Throws NetError (kTooLong, kTimeout, kClosed: the peer closed before a byte of
  // it, kReset, kStopped).
  std::string line(size_t max_bytes, uint32_t timeout_ms);
  // Exactly n bytes, no pause between two pieces longer than pause_timeout_ms.
  std::vector<uint8_t> bytes(size_t n, uint32_t pause_timeout_ms);
  // Waits up to timeout_ms for the peer to send or close; true when something arrived.
  bool wait_readable(uint32_t timeout_ms);

 private:
  size_t fill(uint32_t timeout_ms);  // appends to buffer_, returns the count read
  int fd_, stop_fd_;
  Deadline deadline_;
  std::vector<uint8_t> buffer_;
  size_t start_ = 0;
};

// Writes all bytes, no pause longer than timeout_ms. Throws NetError.
void write_all(int fd, const void* data, size_t n, uint32_t timeout_ms, int stop_fd = -1);

}  // namespace camera::net
