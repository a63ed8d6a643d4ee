#include "capture/board_alarm.h"

#include "util/printable.h"

namespace capture {

std::string alarm_advice(const std::string& name) {
  if (name == "estop") {
    return "the e-stop button was pressed (or ESTOP sent): release it and check that the object "
           "has not moved";
  }
  if (name == "stall") {
    return "the DC motor was driven for 500 ms without an encoder count: free the platter, check "
           "the encoder's wiring";
  }
  if (name == "homing_failed") {
    return "no home switch edge within 1.25 platter turns: check the switch, its magnet or flag "
           "and its wiring";
  }
  if (name == "watchdog") {
    return "the firmware stopped answering and the watchdog restarted it: keep scan.log and "
           "report it";
  }
  return "see docs/firmware.md for its cause";
}

AlarmLatched::AlarmLatched(const std::string& name)
    : std::runtime_error("the board latched alarm " + util::printable(name, 40) + ": " +
                         alarm_advice(name) +
                         "; the motor is off and every move is refused until `scanhost board "
                         "clear`"),
      name_(name) {}

}  // namespace capture
