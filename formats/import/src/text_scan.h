// A cursor over ASCII mesh text (PLY, OFF, STL). Numbers go through std::from_chars:
// locale-independent and much faster than iostreams on multi-megabyte files.
#pragma once

#include <charconv>
#include <cstdint>
#include <string_view>
#include <system_error>

namespace shardkit::io::detail {

inline bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

// Parses a whole token as a double; accepts a leading '+' (from_chars does not),
// and nan/inf, which readers pass through unchanged.
inline bool to_double(std::string_view s, double& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size() && !s.empty();
}

inline bool to_int(std::string_view s, std::int64_t& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size() && !s.empty();
}

class TextCursor {
 public:
  TextCursor(const char* begin, const char* end) : p_(begin), end_(end) {}
  explicit TextCursor(std::string_view s) : p_(s.data()), end_(s.data() + s.size()) {}

  // The next whitespace-separated token, crossing line ends; empty at the end.
  std::string_view token() {
    while (p_ < end_ && is_space(*p_)) ++p_;
    const char* start = p_;
    while (p_ < end_ && !is_space(*p_)) ++p_;
    return {start, static_cast<std::size_t>(p_ - start)};
  }

  // The rest of the current line without its line end; moves past it.
  std::string_view line() {
    const char* start = p_;
    while (p_ < end_ && *p_ != '\n') ++p_;
    const char* stop = p_;
    if (p_ < end_) ++p_;
    if (stop > start && stop[-1] == '\r') --stop;
    return {start, static_cast<std::size_t>(stop - start)};
  }

  bool at_end() const { return p_ >= end_; }
  const char* position() const { return p_; }

 private:
  const char* p_;
  const char* end_;
};

}  // namespace shardkit::io::detail
