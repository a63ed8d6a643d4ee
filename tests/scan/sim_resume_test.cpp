// Ctrl-C in the middle of `scanhost scan --sim` (the real binary, SIGINT as a terminal sends it),
// then `--resume`: the folder ends up as an uninterrupted scan's would, and the motor was stopped
// (decelerated, outputs off) on the way out.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "sim_scan_checks.h"

namespace {
namespace fs = std::filesystem;
using namespace std::chrono_literals;

const fs::path kTmp = fs::path(testing::TempDir()) / "scan_sim_resume";

// Starts scanhost with `args`, its output into `log`; the child dies with the test.
pid_t spawn(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t pid = fork();
  if (pid != 0) return pid;
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  std::FILE* out = std::fopen(log.c_str(), "w");
  if (out == nullptr) _exit(126);
  dup2(fileno(out), STDOUT_FILENO);
  dup2(fileno(out), STDERR_FILENO);
  std::vector<char*> argv{const_cast<char*>(SCANHOST_BINARY)};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  execv(SCANHOST_BINARY, argv.data());
  _exit(127);
}

int wait_exit(pid_t pid) {
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string text_of(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

size_t journal_lines(const fs::path& dir) {
  std::ifstream in(dir / "journal.jsonl");
  size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

std::vector<std::string> sim_flags() {
  return {"--sim",       "--sim-object", "vase",   "--sim-width",     "160", "--sim-height", "120",
          "--sim-speed", "20",           "--home", "--no-reconstruct"};
}

std::vector<std::string> with(std::vector<std::string> head, const std::vector<std::string>& tail) {
  head.insert(head.end(), tail.begin(), tail.end());
  return head;
}

TEST(SimScanResume, CtrlCThenResumeGivesTheUninterruptedFolder) {
  constexpr int kImages = 20;
  fs::remove_all(kTmp);
  fs::create_directories(kTmp);
  const fs::path cut = kTmp / "cut", whole = kTmp / "whole";

  const pid_t scan =
      spawn(with({"scan", "--images", std::to_string(kImages), "--out", cut.string()}, sim_flags()),
            kTmp / "cut.log");
  const auto deadline = std::chrono::steady_clock::now() + 90s;
  while (journal_lines(cut) < 6 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(20ms);
  ASSERT_GE(journal_lines(cut), 6u) << text_of(kTmp / "cut.log");
  kill(scan, SIGINT);
  ASSERT_EQ(wait_exit(scan), 130) << text_of(kTmp / "cut.log");
  const size_t kept = journal_lines(cut);
  EXPECT_LT(kept, static_cast<size_t>(kImages)) << "the scan ended before Ctrl-C took effect";
  const std::string cut_log = text_of(kTmp / "cut.log");
  EXPECT_NE(cut_log.find("scan interrupted: " + std::to_string(kept) + "/20"), std::string::npos)
      << cut_log;
  EXPECT_NE(text_of(cut / "scan.log").find("motor stopped, outputs off"), std::string::npos)
      << text_of(cut / "scan.log");
  for (const fs::directory_entry& e : fs::directory_iterator(cut / "images")) {
    EXPECT_NE(e.path().extension(), ".tmp") << "a half-written image was left: " << e.path();
  }

  const pid_t resume =
      spawn(with({"scan", "--resume", cut.string()}, sim_flags()), kTmp / "resume.log");
  ASSERT_EQ(wait_exit(resume), 0) << text_of(kTmp / "resume.log");
  EXPECT_NE(text_of(kTmp / "resume.log").find("scan complete: 20/20"), std::string::npos);
  const pid_t uninterrupted = spawn(
      with({"scan", "--images", std::to_string(kImages), "--out", whole.string()}, sim_flags()),
      kTmp / "whole.log");
  ASSERT_EQ(wait_exit(uninterrupted), 0) << text_of(kTmp / "whole.log");

  simscan::expect_complete_scan(cut, kImages, 0.05);
  simscan::expect_complete_scan(whole, kImages, 0.05);
  const std::vector<simscan::Shot> a = simscan::read_scan(cut), b = simscan::read_scan(whole);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].file, b[i].file);
    EXPECT_EQ(a[i].commanded_deg, b[i].commanded_deg);
    EXPECT_NEAR(a[i].true_deg - a[0].true_deg, b[i].true_deg - b[0].true_deg, 0.05) << "shot " << i;
  }

  // On a complete folder --resume changes nothing.
  const std::string journal = text_of(cut / "journal.jsonl");
  const pid_t again =
      spawn(with({"scan", "--resume", cut.string()}, sim_flags()), kTmp / "again.log");
  ASSERT_EQ(wait_exit(again), 0) << text_of(kTmp / "again.log");
  EXPECT_NE(text_of(kTmp / "again.log").find("nothing to do"), std::string::npos);
  EXPECT_EQ(text_of(cut / "journal.jsonl"), journal);
}

}  // namespace
