#include "capture/progress.h"

#include <cmath>
#include <cstdio>
#include <ostream>

namespace capture {

Progress::Progress(std::ostream& out, int total, bool interactive)
    : out_(out), total_(total), interactive_(interactive) {}

std::string Progress::render(int done, int total, double angle_deg, double eta_s) {
  constexpr int kWidth = 30;
  const int filled = total > 0 ? done * kWidth / total : kWidth;
  std::string bar = "[" + std::string(filled, '#') + std::string(kWidth - filled, '-') + "]";
  const long eta = std::lround(std::max(0.0, eta_s));
  char text[96];
  std::snprintf(text, sizeof text, " %d/%d  %7.2f°  ETA %ld:%02ld", done, total, angle_deg,
                eta / 60, eta % 60);
  return bar + text;
}

void Progress::update(int done, int taken, double angle_deg, double seconds) {
  if (!interactive_) return;
  const double per_shot = taken > 0 ? seconds / taken : 0;
  out_ << "\r" << render(done, total_, angle_deg, per_shot * (total_ - done)) << std::flush;
  drawn_ = true;
}

void Progress::finish() {
  if (drawn_) out_ << "\n";
  drawn_ = false;
}

}  // namespace capture
