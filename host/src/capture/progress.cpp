#include "capture/progress.h"

#include <cmath>
#include <cstdio>
#include <ostream>

#include "util/progress_bar.h"

namespace capture {

Progress::Progress(std::ostream& out, int total, bool interactive)
    : out_(out), total_(total), interactive_(interactive) {}

std::string Progress::render(int done, int total, double angle_deg, double eta_s) {
  char text[96];
  std::snprintf(text, sizeof text, " %d/%d  %7.2f°  ETA ", done, total, angle_deg);
  return util::progress_bar(size_t(std::max(done, 0)), size_t(std::max(total, 0))) + text +
         util::clock_time(eta_s);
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
