#include "sim/platter_history.h"

#include <algorithm>

namespace sim {

PlatterHistory::PlatterHistory(double speedup, size_t capacity)
    : speedup_(speedup), ring_(std::max<size_t>(capacity, 2)) {}

void PlatterHistory::record(double t_s, double angle_deg) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (count_ > 0 && at(count_ - 1).t_s == t_s) {
    ring_[(first_ + count_ - 1) % ring_.size()].deg = angle_deg;
    return;
  }
  if (count_ == ring_.size()) {
    first_ = (first_ + 1) % ring_.size();
    --count_;
  }
  ring_[(first_ + count_) % ring_.size()] = {t_s, angle_deg};
  ++count_;
}

double PlatterHistory::now_s() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return count_ == 0 ? 0.0 : at(count_ - 1).t_s;
}

double PlatterHistory::true_angle_deg(double t_s) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (count_ == 0) return 0.0;
  if (t_s <= at(0).t_s) return at(0).deg;
  if (t_s >= at(count_ - 1).t_s) return at(count_ - 1).deg;
  // Binary search for the first sample later than t_s.
  size_t lo = 0, hi = count_ - 1;
  while (hi - lo > 1) {
    const size_t mid = (lo + hi) / 2;
    (at(mid).t_s <= t_s ? lo : hi) = mid;
  }
  const Sample& a = at(lo);
  const Sample& b = at(hi);
  return a.deg + (b.deg - a.deg) * (t_s - a.t_s) / (b.t_s - a.t_s);
}

}  // namespace sim
