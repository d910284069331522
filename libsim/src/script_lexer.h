// The script's tokens. Statements are one line each, so the lexer works a line at a
// time and '#' ends it.
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

namespace shardkit::sim::detail {

enum class TokenKind { Word, Number, LParen, RParen, Comma, Equals };

struct Token {
  TokenKind kind = TokenKind::Word;
  std::string_view text;   // as written
  std::size_t offset = 0;  // byte offset in the line
  double number = 0;       // Number only
};

// The lines of a script, without their "\n" or "\r\n". An empty text has one empty line.
std::vector<std::string_view> split_lines(std::string_view text);

// Words are [A-Za-z_][A-Za-z0-9_]*. Numbers are what std::from_chars reads, with an
// optional sign, or [+-]inf; NaN and values beyond a double are errors.
// Throws LineError on an unknown character or a malformed number.
std::vector<Token> tokenize_line(std::string_view line);

}  // namespace shardkit::sim::detail
