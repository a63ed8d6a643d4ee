// A latched alarm of the board (protocol/PROTOCOL.md, "Alarm codes"): the motor stopped and
// every motion is refused until CLEAR. Resuming the scan cannot help before that, so the error
// says the alarm, its likely cause and the command that clears it.
#pragma once

#include <stdexcept>
#include <string>

namespace capture {

class AlarmLatched : public std::runtime_error {
 public:
  // `name` as the board writes it (estop, stall, homing_failed, watchdog).
  explicit AlarmLatched(const std::string& name);
  const std::string& name() const { return name_; }

 private:
  std::string name_;
};

// What causes the alarm and what to check before clearing it, for the user.
std::string alarm_advice(const std::string& name);

}  // namespace capture
