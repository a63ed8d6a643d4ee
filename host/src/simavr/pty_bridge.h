// UART0 of a SimulatedBoard on a pseudo-terminal, so that programs which open a serial port
// (scanhost, a terminal) talk to the simulated firmware as to a board on /dev/ttyACM0.
// Written on simavr's UART IRQs rather than parts/uart_pty, which runs its own thread, links a
// fixed path in /tmp and can hang when stopped.
#pragma once

#include <memory>
#include <string>

#include "simavr/simulated_board.h"

namespace avrsim {

class PtyBridge {
 public:
  // Opens a pty pair in raw mode; with a link path, also a symbolic link to its device there
  // (replacing an old link, never another kind of file). Throws std::runtime_error.
  explicit PtyBridge(SimulatedBoard& board, const std::string& link_path = "");
  // Closes the pty and removes the link.
  ~PtyBridge();
  PtyBridge(const PtyBridge&) = delete;
  PtyBridge& operator=(const PtyBridge&) = delete;

  // The device the client opens, e.g. /dev/pts/4.
  const std::string& device() const { return device_; }
  const std::string& link() const { return link_; }

  // Moves bytes both ways without blocking: from the client into the board's queue, and what
  // the board sent out to the client. Call it between run slices.
  void pump();
  // Board output dropped because no client read it (more than 1 MiB waiting).
  size_t dropped_bytes() const { return outbox_->dropped; }

 private:
  SimulatedBoard& board_;
  int master_ = -1;
  int slave_ = -1;  // held open so the master never sees a hang-up between clients
  std::string device_;
  std::string link_;
  // Shared with the board's output listener, which may outlive the bridge.
  struct Outbox {
    std::string bytes;
    size_t dropped = 0;
  };
  std::shared_ptr<Outbox> outbox_ = std::make_shared<Outbox>();
};

}  // namespace avrsim
