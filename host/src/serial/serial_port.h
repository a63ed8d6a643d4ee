// A serial port through libserialport: listing with USB identity, opening at 8N1, and timed
// reads and writes. Errors are reported as SerialError with libserialport's message.
#pragma once

#include <libserialport.h>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace serial {

class SerialError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The port has gone away (a USB unplug): reopen it by name when it comes back.
class PortVanished : public SerialError {
 public:
  using SerialError::SerialError;
};

struct PortInfo {
  std::string name;  // e.g. /dev/ttyACM0
  std::string description;
  std::optional<uint16_t> usb_vid;
  std::optional<uint16_t> usb_pid;
  std::string product;
  std::string manufacturer;
  std::string serial_number;
};

// Every serial port the system reports.
std::vector<PortInfo> list_ports();

// True for the USB IDs of boards that run this firmware: Arduino UNO (2341:0043, 2341:0001),
// CH340 clones (1a86:7523), FTDI adapters (0403:6001).
bool is_likely_board(const PortInfo& port);

// A byte stream with timeouts; the board client talks through this, tests substitute their own.
class ByteStream {
 public:
  virtual ~ByteStream() = default;
  // Writes all bytes or throws.
  virtual void write(const std::string& bytes) = 0;
  // Reads up to `max` bytes, waiting at most timeout_ms for the first; returns "" on timeout.
  virtual std::string read(size_t max, int timeout_ms) = 0;
};

class SerialPort : public ByteStream {
 public:
  // Opens `name` at `baud`, 8N1, no flow control. Throws SerialError naming the port.
  SerialPort(const std::string& name, int baud);
  ~SerialPort() override;
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  void write(const std::string& bytes) override;
  std::string read(size_t max, int timeout_ms) override;
  // Drops whatever is waiting in both directions.
  void flush();
  // Pulses DTR low then high: resets an Arduino through its auto-reset capacitor.
  void pulse_dtr();
  const std::string& name() const { return name_; }

 private:
  [[noreturn]] void fail(const std::string& what, sp_return code) const;

  std::string name_;
  sp_port* port_ = nullptr;
};

}  // namespace serial
