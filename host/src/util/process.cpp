#include "util/process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdlib>
#include <sstream>

#include "util/stop_signal.h"

extern char** environ;

namespace util {

std::optional<std::string> find_program(const std::string& name) {
  if (name.find('/') != std::string::npos) {
    if (access(name.c_str(), X_OK) == 0) return name;
    return std::nullopt;
  }
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/local/bin:/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + name;
    struct stat st {};
    if (stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
        access(candidate.c_str(), X_OK) == 0) {
      return candidate;
    }
  }
  return std::nullopt;
}

namespace {

// Asks the child to end, and makes it after a grace period; the caller reaps it.
void end_child(pid_t pid) {
  kill(pid, SIGTERM);
  for (int waited_ms = 0; waited_ms < 5000; waited_ms += 50) {
    siginfo_t info{};
    if (waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 &&
        info.si_pid == pid) {
      return;
    }
    usleep(50 * 1000);
  }
  kill(pid, SIGKILL);
}

}  // namespace

std::optional<ProcessResult> run_process(const std::vector<std::string>& argv) {
  if (argv.empty() || !find_program(argv[0])) return std::nullopt;
  int pipe_fds[2];
  if (pipe(pipe_fds) != 0) return std::nullopt;

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[0]);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);

  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);

  pid_t pid;
  const int spawn_rc = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(pipe_fds[1]);
  if (spawn_rc != 0) {
    close(pipe_fds[0]);
    return std::nullopt;
  }

  ProcessResult result;
  std::array<char, 4096> chunk;
  bool stopped = false;
  for (;;) {
    pollfd fds[2] = {{pipe_fds[0], POLLIN, 0}, {stop_fd(), POLLIN, 0}};
    if (poll(fds, stopped ? 1 : 2, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    if (!stopped && fds[1].revents != 0) {
      stopped = true;
      end_child(pid);
      break;
    }
    const ssize_t n = read(pipe_fds[0], chunk.data(), chunk.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    result.output.append(chunk.data(), static_cast<size_t>(n));
  }
  close(pipe_fds[0]);

  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  // Ctrl-C at a terminal reaches the child too: it ends first, and the stop is ours to report.
  if (stopped || stop_requested()) throw Interrupted();
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return result;
}

}  // namespace util
