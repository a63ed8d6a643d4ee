// The reconstruction's progress as the terminal shows it: each line as it comes, except that a
// run of "<stage>: view I/N ..." lines (the dense stereo's, one per view) is one line redrawn in
// place, with a bar and the time left, when the output is a terminal. Elsewhere (a log, a pipe)
// every line is kept.
#pragma once

#include <chrono>
#include <iosfwd>
#include <string>

namespace pipeline {

class ProgressLines {
 public:
  ProgressLines(std::ostream& out, bool interactive);
  ~ProgressLines();  // ends a line left open
  ProgressLines(const ProgressLines&) = delete;
  ProgressLines& operator=(const ProgressLines&) = delete;

  void operator()(const std::string& line);

  // The redrawn line for view `done` of `total` of `stage`, e.g.
  // "mvs [#######-------] 12/36  ETA 0:41  images/0011.jpg, 4 sources, 9120 depths, 0.8 s".
  static std::string render(const std::string& stage, size_t done, size_t total, double eta_s,
                            const std::string& rest);

 private:
  std::ostream& out_;
  bool interactive_;
  bool open_ = false;  // a redrawn line is on the screen, not ended
  std::string stage_;  // of the run of view lines being drawn
  std::chrono::steady_clock::time_point started_;
  size_t first_done_ = 0;
};

}  // namespace pipeline
