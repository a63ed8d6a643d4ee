// Numbers shared by both ends of the serial line: protocol version, error and alarm codes,
// machine states. PROTOCOL.md documents each; the numbers never change meaning once released.
#pragma once

#include "protocol/platform.h"

namespace proto {

constexpr uint8_t kProtocolVersion = 1;
constexpr uint32_t kBaudRate = 115200;

// Error codes carried by `err` replies.
enum class Error : uint8_t {
  kNone = 0,
  kLineTooLong = 1,      // more than kMaxCommandLine characters before the end of line
  kBadChecksum = 2,      // the *hh checksum does not match the line
  kBadCharacter = 3,     // a byte outside printable ASCII
  kBadSyntax = 4,        // malformed sequence number, checksum or field
  kUnknownCommand = 5,   // the verb is not in the command table
  kMissingArgument = 6,  // a required key is absent
  kBadArgument = 7,      // an unknown key, or a key given twice, or one too many
  kBadValue = 8,         // the value is not a number of the right form
  kOutOfRange = 9,       // the value is outside its documented range
  kBusy = 10,            // the motion queue is full; retry after a `@done`
  kAlarmLocked = 11,     // an alarm is latched: clear it first
  kWrongState = 12,      // not allowed in the current state (e.g. MOVE while spinning)
  kRxOverflow = 13,      // the receive buffer overflowed: the line was lost
  kNotSupported = 14,    // the configured hardware lacks what the command needs
  kStorage = 15,         // writing the configuration to EEPROM failed verification
};

// Latched alarm causes carried by `@alarm` events and the `alarm=` status field.
enum class Alarm : uint8_t {
  kNone = 0,
  kEstop = 1,         // e-stop input or ESTOP command
  kStall = 2,         // DC motor driven but the encoder reports no motion
  kHomingFailed = 3,  // no home switch edge within one and a bit platter turns
  kWatchdog = 4,      // the board restarted after a watchdog timeout
};

// Machine states reported by STATUS and `?`.
enum class State : uint8_t {
  kIdle = 0,      // outputs may be on (holding) or off
  kMoving = 1,    // a positioning move is running
  kSettling = 2,  // motion finished, waiting the settle time before `@done`
  kSpinning = 3,  // continuous rotation at a set speed
  kHoming = 4,    // seeking the home switch
  kManual = 5,    // speed from the potentiometer on A0
  kAlarm = 6,     // an alarm is latched; motion refused until CLEAR
  kHold = 7,      // a feed hold (`!`) stopped the motion; `~` resumes it, STOP cancels it
};

// Real-time bytes: acted on as they arrive, outside the line buffer.
constexpr char kRealtimeStatus = '?';
constexpr char kRealtimeStop = '!';    // feed hold: decelerate and pause the motion
constexpr char kRealtimeResume = '~';  // cycle start: resume a held motion
constexpr char kRealtimeReset = 0x18;  // Ctrl-X

// Short machine-readable text of each code, as written on the wire.
FlashStr error_text(Error e);
FlashStr alarm_text(Alarm a);
FlashStr state_text(State s);

}  // namespace proto
