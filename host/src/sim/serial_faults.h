// A faulty serial wire: each byte may be dropped, corrupted (one bit flipped) or duplicated,
// independently at the configured rates, with counts of what happened.
#pragma once

#include <cstdint>
#include <random>
#include <string>

namespace sim {

struct SerialFaultRates {
  double drop = 0;  // probability per byte
  double corrupt = 0;
  double duplicate = 0;
};

struct SerialFaultCounts {
  uint64_t bytes = 0;  // bytes that entered the wire
  uint64_t dropped = 0, corrupted = 0, duplicated = 0;
};

class SerialFaults {
 public:
  // Throws std::invalid_argument when a rate is outside 0..1 or they sum above 1.
  SerialFaults(const SerialFaultRates& rates, uint64_t seed);
  // Sends one byte down the wire: appends what comes out (nothing, it, a damaged copy, or it
  // twice).
  void pass(uint8_t byte, std::string& out);
  const SerialFaultCounts& counts() const { return counts_; }

 private:
  SerialFaultRates rates_;
  std::mt19937_64 rng_;
  SerialFaultCounts counts_;
};

}  // namespace sim
