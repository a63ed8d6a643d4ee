// Runs the COLMAP command-line program, one stage at a time, as a subprocess with an argument
// vector; keeps each stage's log and wall time, and turns a failure into an error that names the
// stage and quotes the end of its log.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace colmap {

struct StageTiming {
  std::string name;
  double seconds = 0;
  std::filesystem::path log;
};

class ColmapError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ColmapRunner {
 public:
  using Progress = std::function<void(const std::string&)>;

  // Throws ColmapError, naming the Debian package, when `program` cannot be found.
  ColmapRunner(std::filesystem::path log_dir, Progress progress, std::string program = "colmap");

  // Runs `program command args...` as `stage`; its output goes to <log_dir>/<stage>.log. Throws
  // ColmapError with the stage, exit status and the log's last lines when it fails.
  void run(const std::string& stage, const std::string& command,
           const std::vector<std::string>& args);

  const std::vector<StageTiming>& timings() const { return timings_; }

 private:
  std::filesystem::path log_dir_;
  Progress progress_;
  std::string program_;
  std::vector<StageTiming> timings_;
};

// Why `program` (a name looked up in PATH, or a path) cannot be run as COLMAP, or nullopt.
std::optional<std::string> program_problem(const std::string& program);

// The last `count` lines of `text`.
std::string last_lines(const std::string& text, size_t count);

}  // namespace colmap
