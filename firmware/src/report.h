// Everything the firmware sends: replies (`ok`, `err`) and asynchronous `@` events.
#pragma once

#include "protocol/codes.h"
#include "protocol/line.h"

namespace report {

// Starts a reply or event line in the shared transmit line buffer.
proto::LineWriter begin(proto::FlashStr word);
// Checksums the line and hands it to the UART.
void send(proto::LineWriter& line);
// `@boot` banner: protocol and firmware version.
void boot();
// `err [N<seq>] E<code> <text>`.
void error(bool has_seq, uint16_t seq, proto::Error e);

}  // namespace report
