// ZIP and ZIPS frames written through OpenEXR's core API, each block of lines deflated
// by ISA-L on the parallel layer (exr_zip.cpp says why).
#pragma once

#include <cstdint>
#include <vector>

#include "exr_channels.h"
#include "shardkit/image.h"

namespace shardkit::io::detail {

// The whole file. `one_line`: ZIPS (a block a line), else ZIP (16 lines). Throws on
// a failure of OpenEXR's core (the caller runs it inside guard()).
[[nodiscard]] std::vector<std::uint8_t> encode_zip_exr(const FrameImage& image, const ExrChannels& channels,
                                                       bool one_line, unsigned threads);

}  // namespace shardkit::io::detail
