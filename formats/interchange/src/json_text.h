// JSON written straight into a string, for the big arrays of a glTF document (nodes,
// meshes, accessors, bufferViews): building them as nlohmann values cost a 10,000-part
// file a second of allocations. Doubles are printed by std::to_chars in the shortest
// form that parses back to the same bits, as nlohmann prints them.
#pragma once

#include <charconv>
#include <cstdint>
#include <string>
#include <string_view>

#include "shardkit/vec.h"

namespace shardkit::io::detail {

// Out of line: inlined into long appending functions, GCC 12 warns falsely that the
// append may overlap (-Wrestrict).
// A double with no fraction or exponent gets ".0", as nlohmann writes it: "-0" would
// parse back as the integer 0 and lose the zero's sign.
[[gnu::noinline]] inline void put_number(std::string& out, double v) {
  char text[32];
  char* end = std::to_chars(text, text + sizeof text - 2, v).ptr;
  bool integral = true;
  for (const char* c = text; c != end; ++c) integral &= *c == '-' || (*c >= '0' && *c <= '9');
  if (integral) *end++ = '.', *end++ = '0';
  out.append(text, static_cast<std::size_t>(end - text));
}

[[gnu::noinline]] inline void put_integer(std::string& out, long long v) {
  char text[24];
  const auto end = std::to_chars(text, text + sizeof text, v).ptr;
  out.append(text, static_cast<std::size_t>(end - text));
}

inline void put_vec3(std::string& out, const Vec3& v) {
  out += '[';
  put_number(out, v.x);
  out += ',';
  put_number(out, v.y);
  out += ',';
  put_number(out, v.z);
  out += ']';
}

inline void put_numbers(std::string& out, const double* v, std::size_t n) {
  out += '[';
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) out += ',';
    put_number(out, v[i]);
  }
  out += ']';
}

// The length of the valid UTF-8 sequence at s[i], or 0 when it is not one.
inline std::size_t utf8_length(std::string_view s, std::size_t i) {
  const auto c = static_cast<unsigned char>(s[i]);
  std::size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((static_cast<unsigned char>(s[i + k]) >> 6) != 0x2) return 0;
  return n;
}

// A JSON string. Names come from file names, which need not be UTF-8: a byte that
// starts no valid sequence becomes U+FFFD, as nlohmann's error_handler_t::replace does.
inline void put_string(std::string& out, std::string_view s) {
  out += '"';
  for (std::size_t i = 0; i < s.size();) {
    const char c = s[i];
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
      ++i;
      continue;
    }
    if (static_cast<unsigned char>(c) < 0x20) {
      static constexpr char kHex[] = "0123456789abcdef";
      out += "\\u00";
      out += kHex[(c >> 4) & 0xF];
      out += kHex[c & 0xF];
      ++i;
      continue;
    }
    const std::size_t n = utf8_length(s, i);
    if (n == 0) {
      out += "\xEF\xBF\xBD";
      ++i;
      continue;
    }
    out.append(s.data() + i, n);
    i += n;
  }
  out += '"';
}

// "key": with the comma before it unless it is the first.
inline void put_key(std::string& out, std::string_view key, bool first = false) {
  if (!first) out += ',';
  out += '"';
  out += key;
  out += "\":";
}

}  // namespace shardkit::io::detail
