// Seeking the home switch (or the platter's index pulse): watches for the switch's closing
// edge while the motor turns and gives up after 1.25 platter turns without one.
#pragma once

#include <stdint.h>

namespace homing {

enum class Result : uint8_t { kSeeking, kFound, kFailed };

// Starts watching at position `pos` (steps or counts), `units_per_rev` per platter turn.
void start(int32_t pos, int32_t units_per_rev);
// From the main loop with the current position: kFound once the edge was seen.
Result poll(int32_t pos);
// Where the switch closed.
int32_t edge_position();

}  // namespace homing
