// Errors of the script parser, and where messages get their location. Inside the parser they travel as exceptions (they
// never leave parse_script); the user sees "FILE:LINE:COL: message", the line as
// written and a caret under the column.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "shardkit/sim/script.h"

namespace shardkit::sim::detail {

// An error at a byte offset of the line being parsed; the caller knows which line.
struct LineError {
  std::size_t offset = 0;
  std::string message;
};

// An error on a given line (0-based index), for checks made after that line was read.
struct ScriptError {
  std::size_t line = 0;
  std::size_t offset = 0;
  std::string message;
};

[[noreturn]] void fail_at(std::size_t offset, std::string message);

// 1-based column of a byte offset: UTF-8 continuation bytes do not count, so the
// column is in characters and matches the caret line.
int column_of(std::string_view line, std::size_t offset);

// The three-line message: located(at, message) (at's column is the offset's), the
// line as written, and a caret. Tabs before the column stay tabs so the caret aligns.
[[nodiscard]] std::string format_error(SourceLocation at, std::string_view line, std::size_t offset,
                                       std::string_view message);

// Text for messages: a token as written (shortened if very long), a number as the
// shortest text that reads back the same.
std::string shortened(std::string_view text);
std::string quoted(std::string_view text);  // shortened, in single quotes
std::string number_text(double value);

}  // namespace shardkit::sim::detail
