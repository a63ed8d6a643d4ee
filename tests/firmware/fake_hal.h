// A host stand-in for the chip layer: records what the firmware core sends.
#pragma once

#include <cstdint>
#include <string>

namespace fake_hal {

// Everything written to the UART since the last take_output().
std::string take_output();
// Sets the value hal::millis() returns.
void set_millis(uint32_t ms);

}  // namespace fake_hal
