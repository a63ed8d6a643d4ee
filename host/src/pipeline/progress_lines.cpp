#include "pipeline/progress_lines.h"

#include <ostream>
#include <regex>

#include "util/progress_bar.h"

namespace pipeline {

ProgressLines::ProgressLines(std::ostream& out, bool interactive)
    : out_(out), interactive_(interactive) {}

ProgressLines::~ProgressLines() {
  if (open_) out_ << '\n' << std::flush;
}

std::string ProgressLines::render(const std::string& stage, size_t done, size_t total, double eta_s,
                                  const std::string& rest) {
  return stage + " " + util::progress_bar(done, total, 24) + " " + std::to_string(done) + "/" +
         std::to_string(total) + "  ETA " + util::clock_time(eta_s) + "  " + rest;
}

void ProgressLines::operator()(const std::string& line) {
  static const std::regex view_line(R"(^([a-z_ -]+): view ([0-9]+)/([0-9]+),? ?(.*)$)");
  std::smatch m;
  if (!interactive_ || !std::regex_match(line, m, view_line)) {
    if (open_) out_ << '\n';
    open_ = false;
    out_ << line << '\n' << std::flush;
    return;
  }
  const size_t done = std::stoul(m[2]), total = std::stoul(m[3]);
  const auto now = std::chrono::steady_clock::now();
  if (!open_ || m[1] != stage_) {
    if (open_) out_ << '\n';
    stage_ = m[1];
    started_ = now;
    first_done_ = done;
  }
  // The time left from the views done since this run of lines began (the first took as long as
  // its own line says, which is not known here: it is left out).
  const double elapsed = std::chrono::duration<double>(now - started_).count();
  const size_t timed = done - first_done_;
  const double eta = timed > 0 ? elapsed / double(timed) * double(total - done) : 0;
  // \033[K clears what a longer earlier line left on the right.
  out_ << '\r' << render(stage_, done, total, eta, m[4]) << "\033[K" << std::flush;
  open_ = true;
}

}  // namespace pipeline
