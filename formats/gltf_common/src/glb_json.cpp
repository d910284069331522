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

bool parse_document_json(const std::vector<std::uint8_t>& bytes, Json& out, Failure& failure) {
  const std::uint8_t* begin = bytes.data();
  const std::uint8_t* end = begin + bytes.size();
  if (is_glb(bytes)) {
    // 12-byte header, then the JSON chunk: length, "JSON", text.
    std::uint32_t length = 0;
    if (bytes.size() >= 20) std::memcpy(&length, begin + 12, 4);  // GLB is little-endian, like our hosts
    if (bytes.size() < 20 || length > bytes.size() - 20) {
      return failure.fail("GLB JSON chunk runs past the end of the file");
    }
    begin += 20;
    end = begin + length;
  }
  out = Json::parse(begin, end, nullptr, false);
  if (out.is_discarded() || !out.is_object()) return failure.fail("cannot parse the glTF JSON");
  return true;
}

}  // namespace shardkit::io::detail
