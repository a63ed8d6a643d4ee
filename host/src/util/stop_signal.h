// Ctrl-C (SIGINT) and SIGTERM as a request to stop, seen by every blocking wait of the host: a
// flag that loops poll, and a file descriptor that turns readable, so that a poll(2) on a socket
// or a child's pipe wakes at once instead of at its timeout.
#pragma once

#include <stdexcept>

namespace util {

// A stop was requested; unwinds to the command, which says "interrupted" and exits 130.
class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted") {}
};

// While one lives, SIGINT and SIGTERM request a stop instead of ending the process; the
// handlers from before come back when the outermost goes. The outermost clears an earlier
// request when it is made.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
};

bool stop_requested();
// Readable while a stop is requested; never closed.
int stop_fd();
// What the signal handler does; for tests and for callers that stop for their own reasons.
void request_stop();
void clear_stop();
// Throws Interrupted when a stop was requested.
void throw_if_stopped();

}  // namespace util
