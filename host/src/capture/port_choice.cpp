#include "capture/port_choice.h"

#include <cstdio>

namespace capture {

std::string choose_port(const std::string& requested, const std::vector<serial::PortInfo>& ports) {
  if (requested != "auto") return requested;
  std::vector<const serial::PortInfo*> boards;
  for (const serial::PortInfo& port : ports) {
    if (serial::is_likely_board(port)) boards.push_back(&port);
  }
  if (boards.size() == 1) return boards.front()->name;
  if (boards.empty()) {
    std::string message =
        "no board found: connect the turntable's board by USB, or give its port "
        "with --port, or scan the built-in simulator with --sim";
    if (!ports.empty()) {
      message += " (serial ports present but none looks like a board:";
      for (const serial::PortInfo& port : ports) message += " " + port.name;
      message += ")";
    }
    throw PortChoiceError(message);
  }
  std::string message = "several boards found; choose one with --port:";
  for (const serial::PortInfo* port : boards) {
    char id[16] = "";
    if (port->usb_vid && port->usb_pid)
      std::snprintf(id, sizeof id, " %04x:%04x", *port->usb_vid, *port->usb_pid);
    message += "\n  " + port->name + id + " " + port->product;
  }
  throw PortChoiceError(message);
}

}  // namespace capture
