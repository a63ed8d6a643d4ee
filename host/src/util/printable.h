// Text from outside scanhost (a camera's error message, a board's reply, a file name in a scan
// folder) made safe to print: a terminal would obey its escape sequences, and a newline in it
// could forge a line of the log.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace util {

// `text` with every control character (C0, DEL, C1) and every byte that is not part of valid
// UTF-8 written as an escape (\n, \t, \r, \\, \xNN, \u{NN}), cut after max_chars characters with
// "...(N more bytes)".
std::string printable(std::string_view text, size_t max_chars = 400);

// The same, line by line: newlines are kept (a log's tail stays readable), every line escaped.
std::string printable_lines(std::string_view text, size_t max_chars_per_line = 400);

}  // namespace util
