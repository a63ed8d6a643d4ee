// The progress line of a scan on the terminal: a bar, shots done, the angle and the time left.
#pragma once

#include <iosfwd>
#include <string>

namespace capture {

class Progress {
 public:
  // `interactive`: redraw one line in place (a terminal); otherwise print nothing until finish().
  Progress(std::ostream& out, int total, bool interactive);
  // After a shot: `done` shots in the folder, `taken` of them in this run over `seconds`.
  void update(int done, int taken, double angle_deg, double seconds);
  // Ends the line.
  void finish();
  // The line itself, e.g. "[#####-----] 40/80  175.5°  ETA 0:42".
  static std::string render(int done, int total, double angle_deg, double eta_s);

 private:
  std::ostream& out_;
  int total_;
  bool interactive_;
  bool drawn_ = false;
};

}  // namespace capture
