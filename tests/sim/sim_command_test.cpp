// `scanhost sim` as a user runs it: a child process whose pty (through its --link) the host's
// real serial code opens.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "board/board_client.h"
#include "serial/pty_port.h"
#include "sim/simulator.h"

namespace {

// `scanhost sim` with stdout on a pipe; its "key value" start-up lines read up to "mode".
class SimProcess {
 public:
  explicit SimProcess(std::vector<std::string> args) {
    args.insert(args.begin(), {SCANHOST_PATH, "sim"});
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    int fds[2];
    if (pipe(fds) != 0) throw std::runtime_error("pipe");
    pid_ = fork();
    if (pid_ < 0) throw std::runtime_error("fork");
    if (pid_ == 0) {
      prctl(PR_SET_PDEATHSIG, SIGTERM);  // never outlives a test that crashed
      dup2(fds[1], 1);
      close(fds[0]);
      execv(SCANHOST_PATH, argv.data());
      _exit(127);
    }
    close(fds[1]);
    out_ = fdopen(fds[0], "r");
    for (std::string line; (line = read_line()).size() > 0;) {
      const size_t space = line.find(' ');
      info[line.substr(0, space)] = line.substr(space + 1);
      if (line.rfind("mode", 0) == 0) break;
    }
  }
  ~SimProcess() {
    if (pid_ > 0) stop();
    if (out_ != nullptr) fclose(out_);
  }
  std::string read_line() {
    char buffer[4096];
    if (fgets(buffer, sizeof buffer, out_) == nullptr) return "";
    std::string line(buffer);
    if (!line.empty() && line.back() == '\n') line.pop_back();
    return line;
  }
  // SIGTERM, then the rest of its output and its exit status.
  int stop() {
    kill(pid_, SIGTERM);
    for (std::string line; !(line = read_line()).empty();) rest += line + "\n";
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::map<std::string, std::string> info;
  std::string rest;

 private:
  pid_t pid_ = -1;
  FILE* out_ = nullptr;
};

TEST(SimCommand, ServesThePtyAtItsLinkAndReportsAtExit) {
  const std::string link =
      (std::filesystem::temp_directory_path() / ("scanhost-sim-" + std::to_string(getpid())))
          .string();
  SimProcess sim({"--link", link, "--speed", "4", "--no-camera"});
  ASSERT_EQ(sim.info["link"], link);
  EXPECT_TRUE(serial::is_pseudo_terminal(sim.info["pty"]));
  {
    auto port = serial::open_port(link, 115200);
    board::BoardClient client(*port);
    client.wait_for_boot(5000);
    EXPECT_EQ(client.command("INFO").get("proto"), "1");
  }
  EXPECT_EQ(sim.stop(), 0);
  EXPECT_NE(sim.rest.find("stats time_s="), std::string::npos) << sim.rest;
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::symlink_status(link)))
      << "link removed at exit";
}

// A SIGTERM right after start-up ends it cleanly, with its camera (it once hung in join()).
TEST(SimCommand, StartsTheCameraServer) {
  SimProcess sim({"--speed", "2", "--camera-port", "0", "--object", "vase", "--width", "320",
                  "--height", "240"});
  const std::string camera = sim.info["camera"];
  ASSERT_NE(camera.find("127.0.0.1:"), std::string::npos) << "camera line: " << camera;
  EXPECT_GT(std::stoi(camera.substr(camera.find(':') + 1)), 0);
  EXPECT_EQ(sim.stop(), 0);
}

// --estop-at presses the button (held for good with --estop-for -1): the firmware reports
// alarm 1; --eeprom leaves the chip's 1024-byte image behind.
TEST(SimCommand, EstopAtAndEepromFlags) {
  const std::string eeprom =
      (std::filesystem::temp_directory_path() / ("scanhost-sim-eeprom-" + std::to_string(getpid())))
          .string();
  std::filesystem::remove(eeprom);
  SimProcess sim({"--speed", "4", "--no-camera", "--estop-at", "0.5", "--estop-for", "-1",
                  "--eeprom", eeprom});
  {
    auto port = serial::open_port(sim.info["pty"], 115200);
    board::BoardClient client(*port);
    client.wait_for_boot(5000);
    EXPECT_EQ(client.wait_event("@alarm", std::nullopt, 5000).get_int("code"), 1);
  }
  EXPECT_EQ(sim.stop(), 0);
  EXPECT_NE(sim.rest.find(" estop=1"), std::string::npos) << sim.rest;
  EXPECT_EQ(std::filesystem::file_size(eeprom), 1024u);
  std::filesystem::remove(eeprom);
}

}  // namespace
