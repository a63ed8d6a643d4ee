// How the platter moves in simulated time: the interface through which the platter physics
// tells the virtual camera where the platter truly is, and two simple motions for tests and
// for the stand-alone camera.
#pragma once

#include <chrono>

namespace sim {

// The platter's true angle as a function of simulated time. The physics implements it.
class PlatterClock {
 public:
  virtual ~PlatterClock() = default;
  // Simulated time now, in seconds.
  virtual double now_s() const = 0;
  // True platter angle in degrees (counter-clockwise from above, not wrapped) at simulated time
  // t; called only for t <= now_s().
  virtual double true_angle_deg(double t_s) const = 0;
  // Simulated seconds per wall-clock second (the simulator's speed-up factor).
  virtual double speedup() const { return 1.0; }
};

// Simulated time locked to the wall clock since construction, times a speed-up factor.
class WallTime {
 public:
  explicit WallTime(double speedup = 1.0)
      : start_(std::chrono::steady_clock::now()), speedup_(speedup) {}
  double now_s() const {
    return speedup_ *
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  double speedup() const { return speedup_; }

 private:
  std::chrono::steady_clock::time_point start_;
  double speedup_;
};

// A platter turning at a constant speed (zero: standing still), on wall-locked time.
class SteadyPlatter : public PlatterClock {
 public:
  SteadyPlatter(double angle0_deg, double speed_deg_per_s, double speedup = 1.0)
      : time_(speedup), angle0_(angle0_deg), speed_(speed_deg_per_s) {}
  double now_s() const override { return time_.now_s(); }
  double true_angle_deg(double t_s) const override { return angle0_ + speed_ * t_s; }
  double speedup() const override { return time_.speedup(); }

 private:
  WallTime time_;
  double angle0_, speed_;
};

}  // namespace sim
