#include "sniff.h"

#include <cstring>
#include <string_view>

#include "text_scan.h"

namespace shardkit::io::detail {
namespace {

bool starts_with(const std::vector<std::uint8_t>& bytes, std::string_view prefix) {
  return bytes.size() >= prefix.size() &&
         std::memcmp(bytes.data(), prefix.data(), prefix.size()) == 0;
}

// The first token of the text after leading blanks and '#' comment lines.
std::string_view first_word(const std::vector<std::uint8_t>& bytes) {
  std::size_t n = bytes.size() < 4096 ? bytes.size() : 4096;
  TextCursor cursor(reinterpret_cast<const char*>(bytes.data()),
                    reinterpret_cast<const char*>(bytes.data()) + n);
  for (;;) {
    std::string_view word = cursor.token();
    if (word.empty() || word.front() != '#') return word;
    cursor.line();  // the rest of the comment
  }
}

bool is_off_keyword(std::string_view w) {
  // [ST][C][N][4][n]OFF, as Geomview defines the header.
  return w.size() >= 3 && w.substr(w.size() - 3) == "OFF" &&
         w.find_first_not_of("STCN4n") == w.size() - 3;
}

bool is_obj_keyword(std::string_view w) {
  return w == "v" || w == "vn" || w == "vt" || w == "f" || w == "o" || w == "g" ||
         w == "mtllib" || w == "usemtl" || w == "s";
}

}  // namespace

bool stl_binary_size_matches(const std::vector<std::uint8_t>& bytes) {
  if (bytes.size() < 84) return false;
  std::uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 80, 4);  // little endian: every machine we build for
  return bytes.size() == 84 + 50 * static_cast<std::uint64_t>(n);
}

std::string sniff(const std::vector<std::uint8_t>& bytes) {
  if (starts_with(bytes, "glTF")) return "glb";
  if (starts_with(bytes, "DRACO")) return "drc";
  if (starts_with(bytes, "ply") && bytes.size() > 3 && (bytes[3] == '\n' || bytes[3] == '\r'))
    return "ply";
  if (stl_binary_size_matches(bytes)) return "stl";
  std::string_view word = first_word(bytes);
  if (word == "solid") return "stl";
  if (is_off_keyword(word)) return "off";
  if (!word.empty() && word.front() == '{') return "gltf";
  if (is_obj_keyword(word)) return "obj";
  return "";
}

}  // namespace shardkit::io::detail
