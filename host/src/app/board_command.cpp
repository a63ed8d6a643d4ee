#include "app/board_command.h"

#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "capture/port_choice.h"
#include "util/printable.h"

namespace app {
namespace {

// A whole decimal number, nothing after it.
bool parse_number(const std::string& text, double* value) {
  char* end = nullptr;
  *value = std::strtod(text.c_str(), &end);
  return !text.empty() && end != nullptr && *end == '\0';
}

std::string milli(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", value);
  return text;
}

void print_fields(const board::BoardLine& line, std::ostream& out) {
  for (const auto& [key, value] : line.fields)
    out << key << (value.empty() ? "" : "=" + value) << "\n";
}

// CLEAR, refused while the alarm's cause persists (the e-stop still pressed).
void clear_alarm(capture::Turntable& turntable, std::ostream& out) {
  const board::BoardLine before = turntable.command("STATUS");
  const std::string alarm = before.has("alarm") ? before.get("alarm") : "none";
  try {
    turntable.command("CLEAR");
  } catch (const capture::AlarmLatched&) {
    throw std::runtime_error("alarm " + util::printable(alarm, 40) +
                             " cannot be cleared yet: its cause is still there (" +
                             capture::alarm_advice(alarm) + ")");
  }
  out << (alarm == "none" ? "no alarm was latched" : "alarm " + alarm + " cleared")
      << "; the board no longer counts as homed (steps may have been lost): scan with --home "
         "to find the switch again\n";
}

const char* kUsage =
    "usage: scanhost board info | status | home | move DEG | spin RPM | stop | clear | "
    "config get [KEY] | config set KEY VALUE";

}  // namespace

int run_board(const BoardRequest& request, std::unique_ptr<capture::Link> link, std::ostream& out,
              std::ostream& err) {
  const std::vector<std::string>& a = request.action;
  const std::string verb = a.empty() ? "" : a[0];
  double number = 0;
  const bool plain =
      (verb == "info" || verb == "status" || verb == "home" || verb == "stop" || verb == "clear") &&
      a.size() == 1;
  const bool numeric =
      (verb == "move" || verb == "spin") && a.size() == 2 && parse_number(a[1], &number);
  const bool get = verb == "config" && (a.size() == 2 || a.size() == 3) && a[1] == "get";
  const bool set = verb == "config" && a.size() == 4 && a[1] == "set";
  if (!plain && !numeric && !get && !set) {
    err << "scanhost board: " << (a.empty() ? "an action is required" : "bad action") << "\n"
        << kUsage << "\n";
    return 2;
  }
  try {
    if (!link) {
      link = capture::make_serial_link(capture::choose_port(request.port, serial::list_ports()),
                                       request.baud);
    }
    capture::TurntableOptions options;
    options.boot_timeout_ms = request.boot_timeout_ms;
    capture::Turntable turntable(std::move(link), options);
    turntable.connect();
    if (verb == "info") print_fields(turntable.command("INFO"), out);
    if (verb == "status") print_fields(turntable.command("STATUS"), out);
    if (verb == "home") turntable.home();
    if (verb == "stop") turntable.command("STOP");
    if (verb == "clear") clear_alarm(turntable, out);
    if (verb == "move") out << "deg=" << milli(turntable.move_to(number)) << "\n";
    if (verb == "spin") turntable.spin(number);
    if (get && a.size() == 3) print_fields(turntable.command("GET " + a[2]), out);
    if (get && a.size() == 2) {  // every key, in `@cfg` events before the reply
      turntable.command("GET");
      while (std::optional<board::BoardLine> event = turntable.next_event(200)) {
        if (event->word == "@cfg") print_fields(*event, out);
      }
    }
    if (set) print_fields(turntable.command("SET " + a[2] + "=" + a[3]), out);
  } catch (const std::exception& e) {
    err << "scanhost board: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

void add_board_command(CLI::App& app, int* exit_code) {
  auto request = std::make_shared<BoardRequest>();
  CLI::App* sub = app.add_subcommand(
      "board",
      "Talk to the board by hand: info, status, home, move DEG, spin RPM, stop, clear, "
      "config get|set");
  sub->add_option("action", request->action,
                  "info | status | home | move DEG | spin RPM | stop | clear | "
                  "config get [KEY] | config set KEY VALUE");
  sub->add_option("--port", request->port, "Serial port, or auto (default): the one board found");
  sub->add_option("--baud", request->baud, "Serial speed (default 115200)");
  sub->add_option("--boot-timeout-ms", request->boot_timeout_ms,
                  "Wait for the boot banner (default 3000)");
  sub->callback(
      [request, exit_code] { *exit_code = run_board(*request, nullptr, std::cout, std::cerr); });
}

}  // namespace app
