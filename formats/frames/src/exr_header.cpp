#include "exr_header.h"

#include <algorithm>
#include <cstring>
#include <string_view>

namespace shardkit::io::detail {
namespace {

// OpenEXR's file layout (openexr.com, "OpenEXR File Layout"): the magic number, a
// version word whose high bits flag tiles (0x200), long names (0x400), deep data
// (0x800) and multiple parts (0x1000), then attributes (name, type name, int32 size,
// value) up to an empty name.
constexpr std::uint32_t kMagic = 20000630;
constexpr std::uint32_t kTiled = 0x200, kLongNames = 0x400, kDeep = 0x800, kMultipart = 0x1000;

class HeaderCursor {
 public:
  explicit HeaderCursor(const std::vector<std::uint8_t>& bytes) : bytes_(bytes) {}

  bool read_u32(std::uint32_t& out) {
    if (bytes_.size() - at_ < 4) return false;
    out = std::uint32_t(bytes_[at_]) | std::uint32_t(bytes_[at_ + 1]) << 8 | std::uint32_t(bytes_[at_ + 2]) << 16 |
          std::uint32_t(bytes_[at_ + 3]) << 24;
    at_ += 4;
    return true;
  }
  bool read_i32(std::int32_t& out) {
    std::uint32_t u = 0;
    if (!read_u32(u)) return false;
    std::memcpy(&out, &u, 4);
    return true;
  }
  // A null-terminated name of at most max_length characters. OpenEXR reads at most
  // 31 (255 with the long-names flag) and takes what follows as the next field, so a
  // longer one would be parsed differently here and there: refused.
  void set_long_names(bool long_names) { max_length_ = long_names ? 255 : 31; }
  bool read_name(std::string_view& out) {
    const std::size_t limit = std::min<std::size_t>(bytes_.size() - at_, max_length_ + 1);
    const auto* start = reinterpret_cast<const char*>(bytes_.data() + at_);
    const void* end = std::memchr(start, 0, limit);
    if (!end) return false;
    out = std::string_view(start, static_cast<const char*>(end) - start);
    at_ += out.size() + 1;
    return true;
  }
  bool skip(std::size_t n) {
    if (bytes_.size() - at_ < n) return false;
    at_ += n;
    return true;
  }
  std::size_t at() const { return at_; }

 private:
  const std::vector<std::uint8_t>& bytes_;
  std::size_t at_ = 0;
  std::size_t max_length_ = 31;
};

// The chlist value: (name, int32 pixel type, u8 pLinear, 3 reserved, int32 xSampling,
// int32 ySampling) per channel up to an empty name. UINT and FLOAT take 4 bytes, HALF 2.
bool channel_bytes(HeaderCursor& value, std::size_t end, std::int64_t& bytes_per_pixel) {
  bytes_per_pixel = 0;
  for (;;) {
    std::string_view channel;
    if (value.at() >= end || !value.read_name(channel)) return false;
    if (channel.empty()) return value.at() == end;
    std::int32_t type = 0, x_sampling = 0, y_sampling = 0;
    if (!value.read_i32(type) || !value.skip(4) || !value.read_i32(x_sampling) || !value.read_i32(y_sampling))
      return false;
    if (type < 0 || type > 2) return false;
    bytes_per_pixel += type == 1 ? 2 : 4;
  }
}

// OpenEXR 3.1 reads a value of these types at its fixed size whatever size the file
// declares, so a file whose declared size differs is read one way by OpenEXR and
// another here (a fuzzed `v2f` of size 0 made OpenEXR take the next bytes as a 2 GB
// string): such a header is refused. -1: the declared size is used.
std::int32_t fixed_size(std::string_view type) {
  struct Known {
    std::string_view type;
    std::int32_t size;
  };
  static constexpr Known kKnown[] = {
      {"box2i", 16}, {"box2f", 16}, {"v2i", 8}, {"v2f", 8}, {"v2d", 16}, {"v3i", 12}, {"v3f", 12}, {"v3d", 24},
      {"m33f", 36}, {"m33d", 72}, {"m44f", 64}, {"m44d", 128}, {"int", 4}, {"float", 4}, {"double", 8},
      {"compression", 1}, {"lineOrder", 1}, {"envmap", 1}, {"deepImageState", 1}, {"chromaticities", 32},
      {"keycode", 28}, {"timecode", 8}, {"rational", 8}, {"tiledesc", 9}};
  for (const Known& k : kKnown)
    if (k.type == type) return k.size;
  return -1;
}

// Scanlines a chunk holds for each compression (OpenEXR's Compression enum, in order):
// NONE, RLE, ZIPS, ZIP, PIZ, PXR24, B44, B44A, DWAA, DWAB.
int lines_per_chunk(int compression) {
  static constexpr int kLines[] = {1, 1, 1, 16, 32, 16, 32, 32, 32, 256};
  return compression >= 0 && compression < 10 ? kLines[compression] : 0;
}

}  // namespace

Status check_exr_header(const std::vector<std::uint8_t>& bytes, const std::string& name) {
  HeaderCursor cursor(bytes);
  std::uint32_t magic = 0, version = 0;
  if (!cursor.read_u32(magic) || magic != kMagic) return input_error(name + ": not an OpenEXR file");
  if (!cursor.read_u32(version)) return input_error(name + ": the EXR header ends early");
  if (version & (kTiled | kDeep | kMultipart))
    return input_error(name + ": a tiled, deep or multi-part EXR; only single-part scanline images are read");
  cursor.set_long_names(version & kLongNames);
  bool has_window = false, has_channels = false;
  std::int64_t width = 0, height = 0, bytes_per_pixel = 0;
  int compression = -1;
  for (;;) {
    std::string_view attribute, type;
    if (!cursor.read_name(attribute)) return input_error(name + ": the EXR header is damaged");
    if (attribute.empty()) break;
    std::int32_t size = 0;
    if (!cursor.read_name(type) || !cursor.read_i32(size) || size < 0 || bytes.size() - cursor.at() < std::size_t(size))
      return input_error(name + ": the EXR header is damaged (attribute " + std::string(attribute) + ")");
    const std::size_t end = cursor.at() + std::size_t(size);
    const std::int32_t expected = fixed_size(type);
    if (expected >= 0 && size != expected)
      return input_error(name + ": the EXR header is damaged (attribute " + std::string(attribute) + " of type " +
                         std::string(type) + " has size " + std::to_string(size) + ")");
    if (type == "preview") {
      // Read as width, height and width x height RGBA bytes, whatever the size says.
      std::uint32_t w = 0, h = 0;
      HeaderCursor preview = cursor;
      if (!preview.read_u32(w) || !preview.read_u32(h) || 8 + 4 * std::uint64_t(w) * h != std::uint64_t(size))
        return input_error(name + ": the EXR header is damaged (preview image)");
    }
    if (attribute == "dataWindow" && type == "box2i" && size == 16) {
      std::int32_t box[4];
      for (std::int32_t& v : box)
        if (!cursor.read_i32(v)) return input_error(name + ": the EXR header is damaged");
      width = std::int64_t(box[2]) - box[0] + 1;
      height = std::int64_t(box[3]) - box[1] + 1;
      has_window = true;
    } else if (attribute == "compression" && type == "compression" && size == 1) {
      compression = bytes[cursor.at()];
    } else if (attribute == "channels" && type == "chlist") {
      if (!channel_bytes(cursor, end, bytes_per_pixel)) return input_error(name + ": the EXR channel list is damaged");
      has_channels = true;
    }
    if (cursor.at() > end || !cursor.skip(end - cursor.at())) return input_error(name + ": the EXR header is damaged");
  }
  if (!has_window || !has_channels || compression < 0)
    return input_error(name + ": the EXR header has no data window, channels or compression");
  const int lines = lines_per_chunk(compression);
  if (lines == 0) return input_error(name + ": unknown EXR compression " + std::to_string(compression));
  if (width < 1 || height < 1 || width > kMaxExrSide || height > kMaxExrSide)
    return input_error(name + ": EXR data window " + std::to_string(width) + "x" + std::to_string(height) +
                       " is empty or beyond " + std::to_string(kMaxExrSide) + " pixels a side");
  if (bytes_per_pixel > kMaxExrBytesPerPixel)
    return input_error(name + ": EXR channels of more than " + std::to_string(kMaxExrBytesPerPixel) +
                       " bytes a pixel");
  // Counts against bytes: every chunk of `lines` scanlines has an 8-byte entry in the
  // offset table and at least an 8-byte chunk header (y, size) after it.
  const std::int64_t chunks = (height + lines - 1) / lines;
  const auto after_header = static_cast<std::int64_t>(bytes.size() - cursor.at());
  if (16 * chunks > after_header)
    return input_error(name + ": the EXR header claims " + std::to_string(height) + " scanlines, more than the " +
                       std::to_string(after_header) + " bytes after it hold");
  // What the reader's arrays take (kDecodedBytesPerPixel), against the file: no
  // compression OpenEXR has packs more than about a thousand to one on real images.
  const std::int64_t decoded = width * height * kDecodedBytesPerPixel;
  if (decoded > kDecodedBytesPerFileByte * static_cast<std::int64_t>(bytes.size()) + kDecodedAllowance)
    return input_error(name + ": EXR data window " + std::to_string(width) + "x" + std::to_string(height) +
                       " in " + std::to_string(bytes.size()) + " bytes: more than " +
                       std::to_string(kDecodedBytesPerFileByte) + " bytes decoded for every byte of the file");
  // The line buffer OpenEXR reserves for one chunk.
  if (width * bytes_per_pixel * lines > kMaxExrChunkBytes)
    return input_error(name + ": EXR chunks of " + std::to_string(width * bytes_per_pixel * lines) +
                       " bytes (width x bytes a pixel x scanlines a chunk), more than " +
                       std::to_string(kMaxExrChunkBytes));
  return {};
}

}  // namespace shardkit::io::detail
