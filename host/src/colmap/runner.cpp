#include "colmap/runner.h"

#include <chrono>
#include <fstream>
#include <iomanip>
#include <optional>
#include <sstream>

#include "util/disk_space.h"
#include "util/printable.h"
#include "util/process.h"

namespace colmap {

std::string last_lines(const std::string& text, size_t count) {
  size_t start = text.size();
  if (start > 0 && text[start - 1] == '\n') --start;
  for (size_t lines = 0; start > 0; --start) {
    if (text[start - 1] == '\n' && ++lines == count) break;
  }
  return text.substr(start);
}

std::optional<std::string> program_problem(const std::string& program) {
  if (util::find_program(program)) return std::nullopt;
  if (program.find('/') != std::string::npos) {
    return "'" + util::printable(program) +
           "' is not an executable program (give COLMAP's colmap binary)";
  }
  return "'" + util::printable(program) +
         "' not found in PATH: install COLMAP 3.8, Debian package colmap "
         "(sudo apt-get install colmap, or bash scripts/install-deps.sh)";
}

ColmapRunner::ColmapRunner(std::filesystem::path log_dir, Progress progress, std::string program)
    : log_dir_(std::move(log_dir)), progress_(std::move(progress)), program_(std::move(program)) {
  if (const std::optional<std::string> problem = program_problem(program_)) {
    throw ColmapError(*problem);
  }
  std::filesystem::create_directories(log_dir_);
}

void ColmapRunner::run(const std::string& stage, const std::string& command,
                       const std::vector<std::string>& args) {
  std::vector<std::string> argv{program_, command};
  argv.insert(argv.end(), args.begin(), args.end());
  if (progress_) progress_(stage + ": colmap " + command);

  const auto start = std::chrono::steady_clock::now();
  const auto result = util::run_process(argv);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const std::filesystem::path log = log_dir_ / (stage + ".log");
  std::ofstream out(log);
  for (const std::string& arg : argv) out << arg << ' ';
  out << "\n\n" << (result ? result->output : std::string("(could not start)\n"));
  out.close();
  const bool log_written = !out.fail();
  timings_.push_back({stage, seconds, log});

  if (!result || result->exit_code != 0) {
    std::ostringstream message;
    message << "COLMAP stage '" << stage << "' (colmap " << command << ") failed";
    if (result) message << " with exit status " << result->exit_code;
    // A full disk is the likeliest cause of a stage failing on files it wrote itself, and
    // COLMAP then says only that it could not read them.
    if (const std::optional<std::string> full = util::disk_full_note(log_dir_)) {
      message << ": " << *full;
    } else if (!log_written) {
      message << "; its log " << log.string() << " could not be written";
    } else {
      message << "; log " << log.string() << " ends with:\n"
              << util::printable_lines(last_lines(result ? result->output : "", 15));
    }
    throw ColmapError(message.str());
  }
  if (progress_) {
    std::ostringstream done;
    done << stage << ": done in " << std::fixed << std::setprecision(1) << seconds << " s";
    progress_(done.str());
  }
}

}  // namespace colmap
