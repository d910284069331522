// Gives written arguments (script_args.h) their meaning: matches them to a catalogue
// entry's parameters, checks types, fills defaults, builds domains and checks ranges.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "catalogue.h"
#include "script_args.h"

namespace shardkit::sim::detail {

// The words that stand for +inf where a number is taken: inf, infinity.
[[nodiscard]] bool is_infinity_word(const Item& item);

// Values in the catalogue's order, and where each was written (the call's name for a
// default) so a range check can point at it.
struct Bound {
  std::vector<Value> values;
  std::vector<std::size_t> offsets;
};

class Binder {
 public:
  // line_start: the file and line number of `line` (its column is unused).
  Binder(std::string_view line, SourceLocation line_start) : line_(line), line_start_(std::move(line_start)) {}

  // Positional arguments first, in the catalogue's order; a Vector parameter takes a
  // "(x, y, z)" item or three positional numbers. Then named ones, then defaults.
  // pieces_ok: whether a Domain parameter may be Pieces(...): an action's may, the
  // source state's (velocities and up vectors, not places) may not.
  Bound bind(std::string_view owner, const std::vector<ParamSpec>& params, const std::vector<Arg>& args,
             std::size_t owner_offset, bool pieces_ok);

  // One item as a parameter's value. point_ok: a "(x, y, z)" for a Domain means Point.
  Value convert(std::string_view owner, const ParamSpec& param, const Item& item, bool named, bool pieces_ok,
                bool point_ok = false);

  DomainSpec domain(const Item& item, bool pieces_ok);

  // Where the first Pieces(...) was written, for "Pieces needs a pieces group".
  std::optional<std::size_t> pieces_offset() const { return pieces_offset_; }

  // "the number 9.8", "the vector (0,1,0)", "the flag true", "the domain Sphere(...)".
  std::string describe(const Item& item) const;

 private:
  std::string_view text(const Item& item) const { return line_.substr(item.begin, item.end - item.begin); }
  SourceLocation location(std::size_t offset) const;
  DomainSpec union_of(const Item& item, bool pieces_ok);

  std::string_view line_;
  SourceLocation line_start_;
  std::optional<std::size_t> pieces_offset_;
};

}  // namespace shardkit::sim::detail
