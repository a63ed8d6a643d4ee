// Which serial port `--port` means: a name as given, or with "auto" the one likely board.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "serial/serial_port.h"

namespace capture {

// No port, or not exactly one likely board: the message says what was found and what to do.
class PortChoiceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `requested` unchanged unless it is "auto"; then the one likely board among `ports`.
std::string choose_port(const std::string& requested, const std::vector<serial::PortInfo>& ports);

}  // namespace capture
