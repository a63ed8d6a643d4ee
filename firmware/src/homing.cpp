#include "homing.h"

#include "hal.h"

namespace homing {
namespace {
int32_t start_pos;
int32_t limit;  // travel allowed before giving up
bool was_active;
bool found;
int32_t edge;
}  // namespace

void start(int32_t pos, int32_t units_per_rev) {
  start_pos = pos;
  limit = units_per_rev + units_per_rev / 4;
  // A switch already closed must open first: only a closing edge marks home.
  was_active = hal::home_active();
  found = false;
}

Result poll(int32_t pos) {
  if (found) return Result::kFound;
  const bool active = hal::home_active();
  if (active && !was_active) {
    found = true;
    edge = pos;
    return Result::kFound;
  }
  was_active = active;
  const int32_t travel = pos - start_pos;
  return (travel > limit || travel < -limit) ? Result::kFailed : Result::kSeeking;
}

int32_t edge_position() {
  return edge;
}

}  // namespace homing
