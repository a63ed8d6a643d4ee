#include "app/ports_command.h"

#include <cstdio>
#include <iostream>

#include "serial/serial_port.h"

namespace app {
namespace {

std::string usb_id(const serial::PortInfo& port) {
  if (!port.usb_vid || !port.usb_pid) return "-";
  char text[10];
  std::snprintf(text, sizeof text, "%04x:%04x", *port.usb_vid, *port.usb_pid);
  return text;
}

int print_ports() {
  const std::vector<serial::PortInfo> ports = serial::list_ports();
  if (ports.empty()) {
    std::cout << "no serial ports found (scanhost scan --sim runs without a board)\n";
    return 0;
  }
  std::printf("%-20s %-10s %-28s %-16s %s\n", "PORT", "USB ID", "PRODUCT", "SERIAL", "");
  for (const serial::PortInfo& port : ports) {
    const std::string product = port.product.empty() ? port.description : port.product;
    std::printf("%-20s %-10s %-28s %-16s %s\n", port.name.c_str(), usb_id(port).c_str(),
                product.substr(0, 28).c_str(), port.serial_number.c_str(),
                serial::is_likely_board(port) ? "<- likely board" : "");
  }
  return 0;
}

}  // namespace

void add_ports_command(CLI::App& app, int* exit_code) {
  app.add_subcommand("ports",
                     "List serial ports with USB VID:PID, product and serial; mark likely boards")
      ->callback([exit_code] {
        try {
          *exit_code = print_ports();
        } catch (const serial::SerialError& e) {
          std::cerr << "scanhost ports: " << e.what() << '\n';
          *exit_code = 1;
        }
      });
}

}  // namespace app
