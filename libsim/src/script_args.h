// The arguments of a statement as written, before anything knows what they mean:
//   arg  := WORD '=' item | item            (commas between args are optional)
//   item := NUMBER | '(' NUMBER{3} ')' | WORD | WORD '(' arg* ')'
// Binding them to a catalogue entry (bind_args.h) gives them types; a bare vector
// "x y z" is three Number items until then.
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include "script_lexer.h"
#include "shardkit/vec.h"

namespace shardkit::sim::detail {

constexpr int kMaxNesting = 32;  // domains inside domains; deeper is an error, not a deep stack

struct Arg;

enum class ItemKind { Number, Vector, Word, Call };

struct Item {
  ItemKind kind = ItemKind::Number;
  std::size_t begin = 0, end = 0;  // byte range in the line, for messages
  double number = 0;               // Number
  Vec3 vector;                     // Vector
  std::string_view word;           // Word, and a Call's name
  std::vector<Arg> args;           // Call
};

struct Arg {
  std::string_view name;  // empty for a positional argument
  std::size_t name_offset = 0;
  Item value;
  bool named() const { return !name.empty(); }
};

// The arguments in tokens[first..]. Throws LineError on a syntax error.
std::vector<Arg> parse_arguments(const std::vector<Token>& tokens, std::size_t first);

}  // namespace shardkit::sim::detail
