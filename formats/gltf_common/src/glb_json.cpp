#include "glb_json.h"

#include <cstring>

namespace shardkit::io::detail {

const Json* member(const Json& object, const char* key) {
  if (!object.is_object()) return nullptr;
  auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

bool is_glb(const std::vector<std::uint8_t>& bytes) {
  return bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
}

namespace {

// GLB is little-endian, like every host we build on.
std::uint32_t u32(const std::uint8_t* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  std::uint8_t raw[4];
  std::memcpy(raw, &v, 4);
  out.insert(out.end(), raw, raw + 4);
}

}  // namespace

bool find_glb_json_chunk(const std::vector<std::uint8_t>& glb, GlbJsonChunk& chunk) {
  if (glb.size() < 20 || u32(glb.data() + 12) > glb.size() - 20) return false;
  chunk = {20, u32(glb.data() + 12), u32(glb.data() + 16)};
  return true;
}

std::vector<std::uint8_t> with_glb_json(const std::vector<std::uint8_t>& glb, const GlbJsonChunk& chunk,
                                        std::string text) {
  while (text.size() % 4 != 0) text.push_back(' ');  // chunks are 4-byte aligned
  const std::size_t rest = chunk.begin + chunk.size;
  std::vector<std::uint8_t> out(glb.begin(), glb.begin() + 8);  // magic and version
  put_u32(out, static_cast<std::uint32_t>(20 + text.size() + (glb.size() - rest)));
  put_u32(out, static_cast<std::uint32_t>(text.size()));
  put_u32(out, kGlbJson);
  out.insert(out.end(), text.begin(), text.end());
  out.insert(out.end(), glb.begin() + rest, glb.end());
  return out;
}

bool parse_document_json(const std::vector<std::uint8_t>& bytes, Json& out, Failure& failure) {
  const std::uint8_t* begin = bytes.data();
  const std::uint8_t* end = begin + bytes.size();
  if (is_glb(bytes)) {
    GlbJsonChunk chunk;
    if (!find_glb_json_chunk(bytes, chunk)) return failure.fail("GLB JSON chunk runs past the end of the file");
    begin += chunk.begin;
    end = begin + chunk.size;
  }
  out = Json::parse(begin, end, nullptr, false);
  if (out.is_discarded() || !out.is_object()) return failure.fail("cannot parse the glTF JSON");
  return true;
}

}  // namespace shardkit::io::detail
