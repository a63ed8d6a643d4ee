// The platter's true angle over the last minutes of simulated time, recorded by the simulator's
// loop and read by the virtual camera from its own threads (sim::PlatterClock).
#pragma once

#include <cstdint>
#include <mutex>
#include <vector>

#include "sim/scene_motion.h"

namespace sim {

class PlatterHistory : public PlatterClock {
 public:
  // Keeps `capacity` samples; the loop records one at least every half millisecond.
  explicit PlatterHistory(double speedup, size_t capacity = 480000);

  // Appends the angle at simulated time t_s (t_s never decreases).
  void record(double t_s, double angle_deg);

  double now_s() const override;
  // Linear between samples; before the oldest kept sample, the oldest angle.
  double true_angle_deg(double t_s) const override;
  double speedup() const override { return speedup_; }

 private:
  struct Sample {
    double t_s, deg;
  };
  const Sample& at(size_t i) const { return ring_[(first_ + i) % ring_.size()]; }

  double speedup_;
  mutable std::mutex mutex_;
  std::vector<Sample> ring_;
  size_t first_ = 0, count_ = 0;
};

}  // namespace sim
