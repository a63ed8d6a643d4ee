#include "sim/serial_faults.h"

#include <stdexcept>

namespace sim {

SerialFaults::SerialFaults(const SerialFaultRates& rates, uint64_t seed)
    : rates_(rates), rng_(seed) {
  for (double r : {rates.drop, rates.corrupt, rates.duplicate}) {
    if (!(r >= 0 && r <= 1))
      throw std::invalid_argument("a serial fault rate must be between 0 and 1");
  }
  if (rates.drop + rates.corrupt + rates.duplicate > 1) {
    throw std::invalid_argument("the serial fault rates add up to more than 1");
  }
}

void SerialFaults::pass(uint8_t byte, std::string& out) {
  ++counts_.bytes;
  // One draw per byte picks at most one fault, so each count follows its own rate exactly.
  const double u = std::uniform_real_distribution<double>(0, 1)(rng_);
  if (u < rates_.drop) {
    ++counts_.dropped;
  } else if (u < rates_.drop + rates_.corrupt) {
    ++counts_.corrupted;
    out += static_cast<char>(byte ^ (1u << std::uniform_int_distribution<int>(0, 7)(rng_)));
  } else if (u < rates_.drop + rates_.corrupt + rates_.duplicate) {
    ++counts_.duplicated;
    out += static_cast<char>(byte);
    out += static_cast<char>(byte);
  } else {
    out += static_cast<char>(byte);
  }
}

}  // namespace sim
