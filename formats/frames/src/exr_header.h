// A look at an EXR file's header before OpenEXR opens it. OpenEXR's InputFile sizes its
// line buffers and offset tables from the header's data window, channels and part
// layout as it opens the file, so an 84-byte file could make it reserve 2.4 GB (found
// by the fuzzers). The header is parsed here first and the file refused unless it is
// what render --compare reads: one scanline part (no tiles, deep data or parts) with a
// data window of at most 16384 pixels each way, channels of at most 1024 bytes a
// pixel in all, a chunk (the scanlines compressed together) of at most 256 MiB, and as
// many scanlines as its offset table and chunk headers have bytes for.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "shardkit/result.h"

namespace shardkit::io::detail {

inline constexpr std::int64_t kMaxExrSide = 16384;
inline constexpr std::int64_t kMaxExrBytesPerPixel = 1024;
inline constexpr std::int64_t kMaxExrChunkBytes = std::int64_t{256} << 20;

Status check_exr_header(const std::vector<std::uint8_t>& bytes, const std::string& name);

}  // namespace shardkit::io::detail
