// turntable-simavr: runs the real firmware image on a simulated ATmega328P with its UART on a
// pseudo-terminal, so scanhost (or a terminal) can talk to it as to a board.
#include <CLI/CLI.hpp>

#include <signal.h>

#include <cstdio>
#include <iostream>
#include <memory>

#include "simavr/pty_bridge.h"
#include "simavr/simulated_board.h"

namespace {

volatile sig_atomic_t stop_requested = 0;

void request_stop(int) {
  stop_requested = 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "turntable-simavr: the turntable firmware on a simulated ATmega328P, UART0 on a pty"};
  std::string elf;
  std::string link;
  std::string edges_path;
  bool fast = false;
  double seconds = 0;
  uint32_t pot_mv = 2500;
  app.add_option("--elf", elf, "Firmware image (turntable.elf)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--pty-link", link, "Also make this path a symbolic link to the pty");
  app.add_flag("--fast", fast, "Run as fast as possible instead of in real time");
  app.add_option("--seconds", seconds,
                 "Stop after this much simulated time (default: until signalled)")
      ->check(CLI::PositiveNumber);
  app.add_option("--pot-mv", pot_mv, "Potentiometer voltage on A0 in millivolts")
      ->check(CLI::Range(0u, 5000u));
  app.add_option("--edges", edges_path, "Write every output edge as 'cycle pin level' lines here");
  CLI11_PARSE(app, argc, argv);

  std::unique_ptr<std::FILE, int (*)(std::FILE*)> edges(nullptr, std::fclose);
  if (!edges_path.empty()) {
    edges.reset(std::fopen(edges_path.c_str(), "w"));
    if (!edges) {
      std::cerr << "turntable-simavr: cannot write '" << edges_path << "'\n";
      return 1;
    }
  }
  try {
    avrsim::SimulatedBoard board(elf);
    avrsim::PtyBridge bridge(board, link);
    board.set_adc_millivolts(0, pot_mv);
    if (edges) {
      board.on_edge([file = edges.get()](const avrsim::PinEdge& e) {
        std::fprintf(file, "%llu %s %d\n", static_cast<unsigned long long>(e.cycle),
                     avrsim::output_name(e.pin), e.level ? 1 : 0);
      });
    }
    board.on_reset([](uint64_t cycle, avrsim::ResetCause cause) {
      std::cout << "reset cycle=" << cycle << " cause=" << avrsim::reset_cause_name(cause)
                << std::endl;
    });
    std::cout << "pty=" << bridge.device() << "\n";
    if (!bridge.link().empty()) std::cout << "link=" << bridge.link() << "\n";
    std::cout << std::flush;

    struct sigaction action {};
    action.sa_handler = request_stop;
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);

    board.set_realtime(!fast);
    const uint64_t limit = seconds > 0 ? avrsim::SimulatedBoard::cycles_of(seconds) : 0;
    constexpr uint64_t kSlice = avrsim::kCpuHz / 1000;  // pty latency of 1 ms simulated
    while (!stop_requested && (limit == 0 || board.cycle() < limit)) {
      bridge.pump();
      if (!board.run_for(kSlice)) {
        std::cerr << "turntable-simavr: " << board.stop_reason() << " at cycle " << board.cycle()
                  << "\n";
        return 1;
      }
    }
    bridge.pump();
    std::cout << "cycles=" << board.cycle() << " seconds=" << board.seconds()
              << " resets=" << board.reset_count() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "turntable-simavr: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
