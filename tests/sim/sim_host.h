// What the simulator tests share: a host connected to the simulator the way scanhost connects to
// a board, and the e-stop check that both the host-built core and the real firmware binary pass.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <string>
#include <thread>

#include "board/board_client.h"
#include "serial/pty_port.h"
#include "sim/simulator.h"

namespace sim_test {

struct Host {
  explicit Host(const std::string& port_name)
      : port(serial::open_port(port_name, 115200)), client(*port) {}
  std::unique_ptr<serial::ByteStream> port;
  board::BoardClient client;
};

// Presses the e-stop `into_move` after a MOVE of 180° starts: the firmware must stop at once,
// report alarm 1, step no more, and refuse CLEAR (error 11) until the button is released; then
// the release and a CLEAR that is accepted.
inline void expect_estop_stops_the_move(sim::Simulator& simulator, Host& host,
                                        std::chrono::milliseconds into_move) {
  using namespace std::chrono_literals;
  host.client.command("MOVE deg=180");
  std::this_thread::sleep_for(into_move);
  simulator.set_estop(true);
  const board::BoardLine alarm = host.client.wait_event("@alarm", std::nullopt, 5000);
  EXPECT_EQ(alarm.get_int("code"), 1) << alarm.raw;
  std::this_thread::sleep_for(200ms);
  const sim::SimStats stopped = simulator.stats();
  EXPECT_TRUE(stopped.estop);
  EXPECT_GT(stopped.platter_deg, 1.0);
  EXPECT_LT(stopped.platter_deg, 170.0) << "the move was cut short";
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(simulator.stats().commanded_steps, stopped.commanded_steps)
      << "no step after the alarm";
  EXPECT_NEAR(simulator.stats().platter_deg, stopped.platter_deg, 0.5)
      << "the free platter coasts little";
  try {
    host.client.command("CLEAR");
    ADD_FAILURE() << "CLEAR accepted while the e-stop is pressed";
  } catch (const board::BoardError& e) {
    EXPECT_EQ(e.code(), 11) << e.what();
  }
  simulator.set_estop(false);
  std::this_thread::sleep_for(200ms);  // the firmware's 20 ms debounce, at any speed-up
  EXPECT_EQ(host.client.command("CLEAR").word, "ok");
}

}  // namespace sim_test
