// bench-firmware: the real turntable.elf in the harness, measured from its pins and its UART in
// simulated time, printed as name=value lines next to the targets (GRBL's figures on
// this chip) and the ratio of each. A figure the firmware cannot give yet (a verb missing, the
// move never finished) is printed as "n/a" with the reason, and the exit status is 1.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "simavr/signals.h"
#include "simavr/simulated_board.h"
#include "simavr/wire_console.h"
#include "util/process.h"

namespace {

using avrsim::SimulatedBoard;

// One freshly booted board with its coil steps recorded.
struct Rig {
  explicit Rig(const std::string& elf) : board(elf), console(board) {
    board.on_coils([this](uint64_t cycle, uint8_t coils) { steps.on_coils(cycle, coils); });
    if (!console.wait_event("@boot", 0.5)) throw std::runtime_error("no @boot from the firmware");
  }
  // Sends a command that must succeed.
  void ok(const std::string& command) {
    const auto reply = console.command(command, 0.5);
    if (!reply || reply->word() != "ok") {
      throw std::runtime_error("'" + command + "' got " + (reply ? reply->raw : "no reply"));
    }
  }
  // Half-step mode at this speed and acceleration, no settle time.
  void configure(int max_speed, int accel) {
    for (const std::string& setting :
         {std::string("motor=0"), std::string("step_mode=2"),
          "max_speed=" + std::to_string(max_speed), "accel=" + std::to_string(accel),
          std::string("settle_ms=0")}) {
      ok("SET " + setting);
    }
  }
  SimulatedBoard board;
  avrsim::WireConsole console;
  avrsim::StepCounter steps;
};

// Highest step rate held over `window` consecutive steps.
double peak_sustained_rate(const std::vector<avrsim::StepCounter::Step>& steps, size_t window) {
  double best = 0;
  for (size_t i = 0; i + window < steps.size(); ++i) {
    const uint64_t span = steps[i + window].cycle - steps[i].cycle;
    best = std::max(best, static_cast<double>(window) * avrsim::kCpuHz / static_cast<double>(span));
  }
  return best;
}

// A long move at the highest max_speed the firmware accepts, with a steep ramp: the rate the
// step ISR and the planner actually sustain. Also checks that no step was lost.
double max_step_rate(const std::string& elf, int max_speed) {
  Rig rig(elf);
  rig.configure(max_speed, 1000000);
  constexpr int kSteps = 60000;
  rig.ok("MOVR steps=" + std::to_string(kSteps));
  if (!rig.console.wait_event("@done", 2.0 * kSteps / 1000.0)) throw std::runtime_error("no @done");
  if (std::llabs(rig.steps.position_half_steps()) != kSteps || rig.steps.bad_transitions() != 0) {
    throw std::runtime_error("the coils made " + std::to_string(rig.steps.position_half_steps()) +
                             " half-steps for " + std::to_string(kSteps));
  }
  return peak_sustained_rate(rig.steps.steps(), 1000);
}

struct Jitter {
  uint64_t peak_to_peak;
  double mean_interval;
};

// Step intervals in the middle half of a constant-speed move, with or without the host
// streaming STATUS commands (stop-and-wait, the next one as soon as the reply is in).
Jitter step_jitter(const std::string& elf, int speed, bool traffic) {
  Rig rig(elf);
  rig.configure(speed, 200000);
  const int steps = speed * 2;  // two seconds
  rig.ok("MOVR steps=" + std::to_string(steps));
  const double limit_s = rig.board.seconds() + 4.0;
  bool done = false;
  while (!done && rig.board.seconds() < limit_s) {
    if (traffic) rig.console.wait_reply(rig.console.send("STATUS"), 0.2);
    done = rig.console.wait_event("@done", traffic ? 0.0 : 0.1).has_value();
  }
  if (!done) throw std::runtime_error("no @done");
  const auto& s = rig.steps.steps();
  if (s.size() < 100) throw std::runtime_error("only " + std::to_string(s.size()) + " steps");
  const size_t first = s.size() / 4, last = s.size() * 3 / 4;
  const double mean = static_cast<double>(s[last - 1].cycle - s[first].cycle) / (last - 1 - first);
  return Jitter{avrsim::interval_jitter(s, first, last), mean};
}

struct Rtt {
  double median_ms;
  double p99_ms;
};

// Round trips of STATUS at the firmware's baud rate: from the first byte of the command on
// the wire to the end of its reply.
Rtt round_trip(const std::string& elf) {
  Rig rig(elf);
  std::vector<double> ms;
  for (int i = 0; i < 300; ++i) {
    const uint16_t seq = rig.console.send("STATUS");
    const auto reply = rig.console.wait_reply(seq, 0.5);
    if (!reply || reply->word() != "ok") {
      throw std::runtime_error("STATUS got " + (reply ? reply->raw : std::string("no reply")));
    }
    ms.push_back(static_cast<double>(reply->cycle - *rig.console.sent_at(seq)) * 1000.0 /
                 avrsim::kCpuHz);
  }
  std::sort(ms.begin(), ms.end());
  return Rtt{ms[ms.size() / 2], ms[ms.size() * 99 / 100]};
}

// Flash (.text + .data) and static RAM (.data + .bss + .noinit), as
// firmware/cmake/check-size.cmake.
std::map<std::string, long> image_size(const std::string& avr_size, const std::string& elf) {
  const std::optional<util::ProcessResult> result = util::run_process({avr_size, "-A", elf});
  if (!result || result->exit_code != 0) throw std::runtime_error("cannot run " + avr_size);
  std::map<std::string, long> sections;
  std::istringstream lines(result->output);
  std::string name;
  for (std::string line; std::getline(lines, line);) {
    long size = 0, address = 0;
    if (std::istringstream(line) >> name >> size >> address) sections[name] = size;
  }
  if (!sections.count(".text")) throw std::runtime_error(avr_size + " found no .text in " + elf);
  return {{"flash_bytes", sections[".text"] + sections[".data"]},
          {"ram_bytes", sections[".data"] + sections[".bss"] + sections[".noinit"]}};
}

class Report {
 public:
  // A figure with its target: ratio = value / target (above 1 is better for rates, worse for
  // jitter, latency and size; the `better` word says which).
  void figure(const std::string& name, double value, double target, const char* better) {
    std::printf("%s=%.6g\ntarget_%s=%.6g\nratio_%s=%.3f\n", name.c_str(), value, name.c_str(),
                target, name.c_str(), value / target);
    const bool met = std::string(better) == "higher" ? value >= target : value <= target;
    std::printf("meets_%s=%s\n", name.c_str(), met ? "yes" : "no");
  }
  void value(const std::string& name, double value) {
    std::printf("%s=%.6g\n", name.c_str(), value);
  }
  void missing(const std::string& name, const std::string& why) {
    std::printf("%s=n/a\n", name.c_str());
    std::fprintf(stderr, "bench-firmware: %s: %s\n", name.c_str(), why.c_str());
    complete_ = false;
  }
  bool complete() const { return complete_; }

 private:
  bool complete_ = true;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "bench-firmware: step rate, step jitter, round trip and size of the real turntable.elf"};
  std::string elf, avr_size = "avr-size";
  int max_speed = 30000;
  int jitter_speed = 4000;
  app.add_option("--elf", elf, "Firmware image (turntable.elf)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--avr-size", avr_size, "avr-size program");
  app.add_option("--max-speed", max_speed, "max_speed for the step rate run (steps/s)");
  app.add_option("--jitter-speed", jitter_speed, "Constant speed of the jitter runs (steps/s)");
  CLI11_PARSE(app, argc, argv);

  Report report;
  try {
    report.figure("max_step_rate_hz", max_step_rate(elf, max_speed), 30000, "higher");
  } catch (const std::exception& e) {
    report.missing("max_step_rate_hz", e.what());
  }
  for (bool traffic : {false, true}) {
    const std::string name = traffic ? "step_jitter_cycles_traffic" : "step_jitter_cycles_idle";
    try {
      const Jitter j = step_jitter(elf, jitter_speed, traffic);
      report.figure(name, static_cast<double>(j.peak_to_peak), traffic ? 64 : 16, "lower");
      report.value(name + "_planned_interval", avrsim::kCpuHz / static_cast<double>(jitter_speed));
      report.value(name + "_mean_interval", j.mean_interval);
    } catch (const std::exception& e) {
      report.missing(name, e.what());
    }
  }
  try {
    const Rtt rtt = round_trip(elf);
    report.value("rtt_ms_median", rtt.median_ms);
    report.value("rtt_ms_p99", rtt.p99_ms);
  } catch (const std::exception& e) {
    report.missing("rtt_ms_median", e.what());
    report.missing("rtt_ms_p99", e.what());
  }
  try {
    const auto size = image_size(avr_size, elf);
    report.figure("flash_bytes", size.at("flash_bytes"), 32256, "lower");
    report.figure("ram_bytes", size.at("ram_bytes"), 1536, "lower");
  } catch (const std::exception& e) {
    report.missing("flash_bytes", e.what());
    report.missing("ram_bytes", e.what());
  }
  return report.complete() ? 0 : 1;
}
