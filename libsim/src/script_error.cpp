#include "script_error.h"

#include <charconv>
#include <cmath>

namespace shardkit::sim::detail {
namespace {

bool is_continuation(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

}  // namespace

void fail_at(std::size_t offset, std::string message) { throw LineError{offset, std::move(message)}; }

int column_of(std::string_view line, std::size_t offset) {
  int column = 1;
  for (std::size_t i = 0; i < offset && i < line.size(); ++i)
    if (!is_continuation(line[i])) ++column;
  return column;
}

std::string format_error(SourceLocation at, std::string_view line, std::size_t offset, std::string_view message) {
  std::string caret;
  for (std::size_t i = 0; i < offset && i < line.size(); ++i) {
    if (line[i] == '\t')
      caret += '\t';
    else if (!is_continuation(line[i]))
      caret += ' ';
  }
  caret += '^';
  at.column = column_of(line, offset);
  std::string out = located(at, message);
  out.append("\n").append(line).append("\n").append(caret);
  return out;
}

std::string shortened(std::string_view text) {
  constexpr std::size_t kMax = 40;  // a megabyte-long word must not make a megabyte message
  if (text.size() <= kMax) return std::string(text);
  return std::string(text.substr(0, kMax)) + "...";
}

std::string quoted(std::string_view text) {
  std::string out(1, '\'');
  out.append(shortened(text)).push_back('\'');
  return out;
}

std::string number_text(double value) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return ec == std::errc() ? std::string(buffer, end) : std::string("?");
}

}  // namespace shardkit::sim::detail

namespace shardkit::sim {

std::string located(const SourceLocation& at, std::string_view message) {
  std::string out = at.file;
  if (at.line > 0) {
    if (!out.empty()) out.append(":");
    out.append(std::to_string(at.line)).append(":").append(std::to_string(at.column));
  }
  if (!out.empty()) out.append(": ");
  return out.append(message);
}

}  // namespace shardkit::sim
