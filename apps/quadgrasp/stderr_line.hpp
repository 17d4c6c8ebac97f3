#pragma once
// The promise of exactly one stderr line per problem: whatever bytes a file name or a value
// holds, a control character is shown escaped (\n, \r, \t, \xNN), never sent to the terminal.
#include <string>

namespace quadgrasp::cli {

// `text` with every control character (below 0x20, and DEL) escaped.
std::string printable(const std::string& text);

// "quadgrasp: error: <message>" / "quadgrasp: warning: <message>", one line on stderr.
void print_error(const std::string& message);
void print_warning(const std::string& message);

}  // namespace quadgrasp::cli
