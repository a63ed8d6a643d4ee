// A pseudo-terminal opened with termios, for the simulator's mock serial port. libserialport
// 0.1.1 refuses ports without a sysfs entry ("Device not found"), which every pty is.
#pragma once

#include <memory>
#include <string>

#include "serial/serial_port.h"

namespace serial {

class PtyPort : public ByteStream {
 public:
  // Opens the pty (or a symlink to one) raw, 8N1. Throws SerialError naming it.
  PtyPort(const std::string& name, int baud);
  ~PtyPort() override;
  PtyPort(const PtyPort&) = delete;
  PtyPort& operator=(const PtyPort&) = delete;

  void write(const std::string& bytes) override;
  std::string read(size_t max, int timeout_ms) override;

 private:
  std::string name_;
  int fd_ = -1;
};

// True when `name` resolves to a pseudo-terminal (/dev/pts/N).
bool is_pseudo_terminal(const std::string& name);

// Opens a board port: libserialport for real ports, PtyPort for pseudo-terminals.
std::unique_ptr<ByteStream> open_port(const std::string& name, int baud);

}  // namespace serial
