#include "protocol/codes.h"

namespace proto {

FlashStr error_text(Error e) {
  switch (e) {
    case Error::kNone:
      return PROTO_STR("none");
    case Error::kLineTooLong:
      return PROTO_STR("line_too_long");
    case Error::kBadChecksum:
      return PROTO_STR("bad_checksum");
    case Error::kBadCharacter:
      return PROTO_STR("bad_character");
    case Error::kBadSyntax:
      return PROTO_STR("bad_syntax");
    case Error::kUnknownCommand:
      return PROTO_STR("unknown_command");
    case Error::kMissingArgument:
      return PROTO_STR("missing_argument");
    case Error::kBadArgument:
      return PROTO_STR("bad_argument");
    case Error::kBadValue:
      return PROTO_STR("bad_value");
    case Error::kOutOfRange:
      return PROTO_STR("out_of_range");
    case Error::kBusy:
      return PROTO_STR("busy");
    case Error::kAlarmLocked:
      return PROTO_STR("alarm_locked");
    case Error::kWrongState:
      return PROTO_STR("wrong_state");
    case Error::kRxOverflow:
      return PROTO_STR("rx_overflow");
    case Error::kNotSupported:
      return PROTO_STR("not_supported");
    case Error::kStorage:
      return PROTO_STR("storage");
  }
  return PROTO_STR("unknown");
}

FlashStr alarm_text(Alarm a) {
  switch (a) {
    case Alarm::kNone:
      return PROTO_STR("none");
    case Alarm::kEstop:
      return PROTO_STR("estop");
    case Alarm::kStall:
      return PROTO_STR("stall");
    case Alarm::kHomingFailed:
      return PROTO_STR("homing_failed");
    case Alarm::kWatchdog:
      return PROTO_STR("watchdog");
  }
  return PROTO_STR("unknown");
}

FlashStr state_text(State s) {
  switch (s) {
    case State::kIdle:
      return PROTO_STR("idle");
    case State::kMoving:
      return PROTO_STR("moving");
    case State::kSettling:
      return PROTO_STR("settling");
    case State::kSpinning:
      return PROTO_STR("spinning");
    case State::kHoming:
      return PROTO_STR("homing");
    case State::kManual:
      return PROTO_STR("manual");
    case State::kAlarm:
      return PROTO_STR("alarm");
    case State::kHold:
      return PROTO_STR("hold");
  }
  return PROTO_STR("unknown");
}

}  // namespace proto
