// Turns received bytes into commands and answers each with exactly one reply.
#pragma once

namespace command {

// Takes one received byte that is not a real-time command.
void receive(char c);

}  // namespace command
