// A look at an EXR file's header before OpenEXR opens it. OpenEXR's InputFile sizes its
// line buffers and offset tables from the header's data window, channels and part
// layout as it opens the file, so an 84-byte file could make it reserve 2.4 GB (found
// by the fuzzers). The header is parsed here first and the file refused unless it is
// what render --compare reads: one scanline part (no tiles, deep data or parts) with a
// data window of at most 16384 pixels each way, channels of at most 1024 bytes a
// pixel in all, a chunk (the scanlines compressed together) of at most 256 MiB, and as
// many scanlines as its offset table and chunk headers have bytes for; and it must not
// decode to more than 1024 times its size (plus 64 MiB).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "shardkit/result.h"

namespace shardkit::io::detail {

inline constexpr std::int64_t kMaxExrSide = 16384;
inline constexpr std::int64_t kMaxExrBytesPerPixel = 1024;
inline constexpr std::int64_t kMaxExrChunkBytes = std::int64_t{256} << 20;
// FrameImage's arrays: RGBA and Z as floats, N as floats, id as uint32 = 36 bytes a
// pixel. A file may decode to at most 1024 of them per byte it has, plus 64 MiB (a
// 1280x720 frame takes 33 MB, whatever its file size).
inline constexpr std::int64_t kDecodedBytesPerPixel = 36;
inline constexpr std::int64_t kDecodedBytesPerFileByte = 1024;
inline constexpr std::int64_t kDecodedAllowance = std::int64_t{64} << 20;

Status check_exr_header(const std::vector<std::uint8_t>& bytes, const std::string& name);

}  // namespace shardkit::io::detail
