// Everything the firmware sends: replies (`ok`, `err`), kept for a retransmitted command, and
// asynchronous `@` events, which never share the reply's buffer.
#pragma once

#include "protocol/codes.h"
#include "protocol/line.h"

namespace report {

// Forgets the stored reply and the host's session (after reset).
void init();
// The host's session id (SESSION id=): 0 after every reset, so a host that set one can tell that
// the board restarted even when the `@boot` line was lost on the way.
uint16_t session();
void set_session(uint16_t id);
// Starts an `ok` reply, with the command's sequence number when it had one.
proto::LineWriter& reply_ok(bool has_seq, uint16_t seq);
// Replaces the reply being built with `err [N<seq>] code=<n> msg=<text>`.
proto::LineWriter& reply_error(bool has_seq, uint16_t seq, proto::Error e);
// Sends the reply and keeps it as the answer to a retransmission of its sequence number.
void send_reply(bool has_seq, uint16_t seq);
// Sends the stored reply again when `seq` is the last answered one; false otherwise.
bool repeat_reply(uint16_t seq);
// A framing error: `err code=<n> msg=<text>` without sequence number, not stored.
void framing_error(proto::Error e);

// Starts an event line (`@boot`, `@done`, ...).
proto::LineWriter& event(proto::FlashStr word);
// Sends the event line.
void send_event();

// A line end, then `@boot proto=1 fw=<version> caps=<list>`.
void boot();
// `@alarm code=<n> msg=<text>`.
void alarm(proto::Alarm a);
// The status fields shared by STATUS and `@status`: state, pos, deg, speed, alarm, out, homed.
void status_fields(proto::LineWriter& line);

}  // namespace report
