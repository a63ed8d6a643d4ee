#include "util/stop_signal.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <mutex>

namespace util {
namespace {

std::atomic<bool> g_stop{false};
int g_pipe[2] = {-1, -1};  // the self-pipe: one byte in it while a stop is requested

void make_pipe() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (pipe2(g_pipe, O_CLOEXEC | O_NONBLOCK) != 0) throw std::runtime_error("stop pipe: no fds");
  });
}

// Async-signal-safe: an atomic store and one write(2) to the pipe, made before any handler.
void signal_safe_stop() {
  if (g_stop.exchange(true) || g_pipe[1] < 0) return;
  const char byte = 1;
  [[maybe_unused]] const ssize_t n = write(g_pipe[1], &byte, 1);
}

extern "C" void on_stop_signal(int) {
  const int saved = errno;  // a handler must leave errno as it found it
  signal_safe_stop();
  errno = saved;
}

std::mutex g_install;
int g_depth = 0;
struct sigaction g_old_int {};
struct sigaction g_old_term {};

}  // namespace

StopSignals::StopSignals() {
  make_pipe();
  const std::lock_guard<std::mutex> lock(g_install);
  if (g_depth++ > 0) return;
  clear_stop();
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &g_old_int);
  sigaction(SIGTERM, &action, &g_old_term);
}

StopSignals::~StopSignals() {
  const std::lock_guard<std::mutex> lock(g_install);
  if (--g_depth > 0) return;
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
}

bool stop_requested() {
  return g_stop.load();
}

int stop_fd() {
  make_pipe();
  return g_pipe[0];
}

void request_stop() {
  make_pipe();  // a caller outside any handler may come first
  signal_safe_stop();
}

void clear_stop() {
  make_pipe();
  char bytes[16];
  while (read(g_pipe[0], bytes, sizeof bytes) > 0) {
  }
  g_stop = false;
}

void throw_if_stopped() {
  if (stop_requested()) throw Interrupted();
}

}  // namespace util
