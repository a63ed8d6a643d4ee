#include "serial/serial_port.h"

#include <sys/stat.h>

#include <chrono>
#include <thread>

namespace serial {
namespace {

std::string text_or_empty(const char* s) {
  return s ? s : "";
}

}  // namespace

std::vector<PortInfo> list_ports() {
  sp_port** ports = nullptr;
  if (sp_list_ports(&ports) != SP_OK) {
    throw SerialError(std::string("cannot list serial ports: ") +
                      text_or_empty(sp_last_error_message()));
  }
  std::vector<PortInfo> result;
  for (sp_port** p = ports; *p != nullptr; ++p) {
    PortInfo info;
    info.name = text_or_empty(sp_get_port_name(*p));
    info.description = text_or_empty(sp_get_port_description(*p));
    int vid = 0;
    int pid = 0;
    if (sp_get_port_transport(*p) == SP_TRANSPORT_USB &&
        sp_get_port_usb_vid_pid(*p, &vid, &pid) == SP_OK) {
      info.usb_vid = static_cast<uint16_t>(vid);
      info.usb_pid = static_cast<uint16_t>(pid);
      info.product = text_or_empty(sp_get_port_usb_product(*p));
      info.manufacturer = text_or_empty(sp_get_port_usb_manufacturer(*p));
      info.serial_number = text_or_empty(sp_get_port_usb_serial(*p));
    }
    result.push_back(std::move(info));
  }
  sp_free_port_list(ports);
  return result;
}

bool is_likely_board(const PortInfo& port) {
  if (!port.usb_vid || !port.usb_pid) return false;
  const uint32_t id = uint32_t{*port.usb_vid} << 16 | *port.usb_pid;
  switch (id) {
    case 0x23410043:  // Arduino UNO R3
    case 0x23410001:  // Arduino UNO (first revision)
    case 0x1a867523:  // CH340 (UNO clones)
    case 0x04036001:  // FTDI FT232R
      return true;
    default:
      return false;
  }
}

SerialPort::SerialPort(const std::string& name, int baud) : name_(name) {
  sp_return rc = sp_get_port_by_name(name.c_str(), &port_);
  if (rc != SP_OK) {
    // libserialport says only "error -1" (a bad argument) for a path that is no serial port.
    struct stat st {};
    if (stat(name.c_str(), &st) != 0) {
      throw SerialError("serial port " + name +
                        " does not exist (scanhost ports lists the boards)");
    }
    if (!S_ISCHR(st.st_mode)) throw SerialError(name + " is not a serial port (not a device)");
    if (rc == SP_ERR_ARG) {
      throw SerialError(name + " is not a serial port (a device, but not one libserialport knows)");
    }
    fail("cannot find", rc);
  }
  rc = sp_open(port_, SP_MODE_READ_WRITE);
  if (rc != SP_OK) {
    sp_free_port(port_);
    port_ = nullptr;
    fail("cannot open", rc);
  }
  if ((rc = sp_set_baudrate(port_, baud)) != SP_OK || (rc = sp_set_bits(port_, 8)) != SP_OK ||
      (rc = sp_set_parity(port_, SP_PARITY_NONE)) != SP_OK ||
      (rc = sp_set_stopbits(port_, 1)) != SP_OK ||
      (rc = sp_set_flowcontrol(port_, SP_FLOWCONTROL_NONE)) != SP_OK) {
    fail("cannot configure", rc);
  }
}

SerialPort::~SerialPort() {
  if (port_ != nullptr) {
    sp_close(port_);
    sp_free_port(port_);
  }
}

void SerialPort::fail(const std::string& what, sp_return code) const {
  const std::string message = what + " serial port " + name_ + ": " +
                              (code == SP_ERR_FAIL ? text_or_empty(sp_last_error_message())
                                                   : "error " + std::to_string(code));
  struct stat st {};
  if (port_ != nullptr && stat(name_.c_str(), &st) != 0)
    throw PortVanished(message + " (the device is gone)");
  throw SerialError(message);
}

void SerialPort::write(const std::string& bytes) {
  const sp_return rc = sp_blocking_write(port_, bytes.data(), bytes.size(), 1000);
  if (rc < 0) fail("cannot write to", rc);
  if (static_cast<size_t>(rc) != bytes.size())
    throw SerialError("write to " + name_ + " timed out");
}

std::string SerialPort::read(size_t max, int timeout_ms) {
  std::string buffer(max, '\0');
  // Wait for the first byte, then take whatever else has already arrived.
  sp_return rc =
      sp_blocking_read_next(port_, buffer.data(), max, static_cast<unsigned>(timeout_ms));
  if (rc < 0) fail("cannot read from", rc);
  if (rc == 0) {
    // A vanished tty reads as end-of-file, not as an error: check that the device is still there.
    struct stat st {};
    if (stat(name_.c_str(), &st) != 0) throw PortVanished("serial port " + name_ + " is gone");
  }
  buffer.resize(static_cast<size_t>(rc));
  return buffer;
}

void SerialPort::flush() {
  const sp_return rc = sp_flush(port_, SP_BUF_BOTH);
  if (rc != SP_OK) fail("cannot flush", rc);
}

void SerialPort::pulse_dtr() {
  sp_return rc = sp_set_dtr(port_, SP_DTR_OFF);
  if (rc != SP_OK) fail("cannot set DTR on", rc);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  rc = sp_set_dtr(port_, SP_DTR_ON);
  if (rc != SP_OK) fail("cannot set DTR on", rc);
}

}  // namespace serial
