// The faulty wire on its own: each fault happens at its configured rate.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/serial_faults.h"

namespace {

// Five binomial standard deviations around n·p.
void expect_rate(uint64_t count, uint64_t n, double p, const char* what) {
  const double mean = n * p, sigma = std::sqrt(n * p * (1 - p));
  EXPECT_NEAR(static_cast<double>(count), mean, 5 * sigma + 1) << what;
}

TEST(SerialFaults, EachFaultAtItsRate) {
  sim::SerialFaults wire({0.05, 0.02, 0.03}, 42);
  std::string out;
  const uint64_t n = 100000;
  for (uint64_t i = 0; i < n; ++i) wire.pass('U', out);
  const auto& c = wire.counts();
  EXPECT_EQ(c.bytes, n);
  expect_rate(c.dropped, n, 0.05, "dropped");
  expect_rate(c.corrupted, n, 0.02, "corrupted");
  expect_rate(c.duplicated, n, 0.03, "duplicated");
  // What came out agrees with the counts: missing, doubled and damaged bytes.
  EXPECT_EQ(out.size(), n - c.dropped + c.duplicated);
  uint64_t damaged = 0;
  for (char ch : out) damaged += ch != 'U';
  EXPECT_EQ(damaged, c.corrupted);
}

TEST(SerialFaults, CleanWirePassesEverything) {
  sim::SerialFaults wire({}, 1);
  std::string out;
  for (char ch : std::string("INFO*12\n")) wire.pass(static_cast<uint8_t>(ch), out);
  EXPECT_EQ(out, "INFO*12\n");
}

TEST(SerialFaults, RejectsImpossibleRates) {
  EXPECT_THROW(sim::SerialFaults({1.5, 0, 0}, 1), std::invalid_argument);
  EXPECT_THROW(sim::SerialFaults({0.6, 0.6, 0}, 1), std::invalid_argument);
}

}  // namespace
