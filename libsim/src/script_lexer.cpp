#include "script_lexer.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <string>

#include "script_error.h"

namespace shardkit::sim::detail {
namespace {

bool is_letter(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
// A number is lexed greedily over these, so "1.2.3" or "4x" is one bad number
// rather than a number followed by something puzzling.
bool is_number_char(char c) { return is_letter(c) || is_digit(c) || c == '.' || c == '+' || c == '-'; }

bool equals_ignoring_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'A' && x <= 'Z') x = static_cast<char>(x - 'A' + 'a');
    if (x != y) return false;
  }
  return true;
}

double read_number(std::string_view text, std::size_t offset) {
  std::string_view body = text;
  bool negative = false;
  if (!body.empty() && (body[0] == '+' || body[0] == '-')) {
    negative = body[0] == '-';
    body.remove_prefix(1);
  }
  if (equals_ignoring_case(body, "inf") || equals_ignoring_case(body, "infinity"))
    return negative ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  // from_chars would also read "nan" and "inf"; only digits may start the body here.
  if (body.empty() || !(is_digit(body[0]) || body[0] == '.')) fail_at(offset, "bad number " + quoted(text));
  double value = 0;
  auto [end, ec] = std::from_chars(body.data(), body.data() + body.size(), value, std::chars_format::general);
  if (ec == std::errc::result_out_of_range) fail_at(offset, "number " + quoted(text) + " is out of range");
  if (ec != std::errc() || end != body.data() + body.size() || std::isnan(value))
    fail_at(offset, "bad number " + quoted(text));
  return negative ? -value : value;
}

std::string describe_byte(char c) {
  auto byte = static_cast<unsigned char>(c);
  if (byte >= 0x21 && byte < 0x7F) return std::string("unexpected character '") + c + "'";
  const char* hex = "0123456789ABCDEF";
  return std::string("unexpected byte 0x") + hex[byte >> 4] + hex[byte & 15];
}

}  // namespace

std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    start = end + 1;
  }
  if (lines.empty()) lines.emplace_back();
  return lines;
}

std::vector<Token> tokenize_line(std::string_view line) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    char c = line[i];
    if (is_space(c)) {
      ++i;
      continue;
    }
    if (c == '#') break;
    std::size_t start = i;
    if (is_letter(c)) {
      while (i < line.size() && (is_letter(line[i]) || is_digit(line[i]))) ++i;
      tokens.push_back({TokenKind::Word, line.substr(start, i - start), start});
    } else if (is_digit(c) || c == '.' || c == '+' || c == '-') {
      while (i < line.size() && is_number_char(line[i])) ++i;
      std::string_view text = line.substr(start, i - start);
      tokens.push_back({TokenKind::Number, text, start, read_number(text, start)});
    } else if (c == '(' || c == ')' || c == ',' || c == '=') {
      TokenKind kind = c == '(' ? TokenKind::LParen
                     : c == ')' ? TokenKind::RParen
                     : c == ',' ? TokenKind::Comma
                                : TokenKind::Equals;
      tokens.push_back({kind, line.substr(start, 1), start});
      ++i;
    } else {
      fail_at(start, describe_byte(c));
    }
  }
  return tokens;
}

}  // namespace shardkit::sim::detail
