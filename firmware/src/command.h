// Turns received bytes into commands and answers each with exactly one reply; a retransmitted
// command (same sequence number as the last answered one) gets the same reply again.
#pragma once

namespace command {

// Forgets any partial line (after reset).
void init();
// Takes one received byte that is not a real-time command.
void receive(char c);
// The current line lost bytes to a receive overflow: drops it and answers `err code=13`.
void overflow();

}  // namespace command
