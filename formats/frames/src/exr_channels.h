// The channels of a frame's EXR (the layout in shardkit/io/exr.h), as plain sources
// that either writer reads: OpenEXR's C++ writer (exr.cpp) and the ZIP writer over its
// core API (exr_zip.cpp).
#pragma once

#include <cstddef>
#include <array>
#include <cstdint>
#include <vector>

#include "shardkit/image.h"

namespace shardkit::io::detail {

enum class ExrSample { Half, Float, Uint };  // 2, 4 and 4 bytes a sample

// How a channel's file samples come from its source samples.
enum class ExrSource {
  Stored,   // as they are: the source has the file's sample type
  Halved,   // float source, rounded to half (the file's sample is Half)
  Negated,  // float source, negated (Nuke's backward layer from the Vector pass)
};

struct ExrChannel {
  const char* name;
  ExrSample sample;           // in the file
  const std::uint8_t* first;  // the source's pixel (0, 0); rows follow one another
  std::size_t pixel_stride;   // bytes from a source pixel to the next
  ExrSource source = ExrSource::Stored;
  int component = 0;          // first - 4 * component is the source pixel's start (4-byte sources)
};

[[nodiscard]] inline std::size_t sample_bytes(ExrSample s) { return s == ExrSample::Half ? 2 : 4; }

// The frame's channels in the order they are added (each writer sorts them by name, as
// OpenEXR stores them), pointing into the FrameImage, which must outlive this. Colour
// and normals are Halved, Nuke's backward layer Negated: the ZIP writer converts them
// line by line as it packs its blocks, in parallel and with no frame-sized copy.
struct ExrChannels {
  std::vector<ExrChannel> list;
  std::vector<std::vector<std::uint8_t>> stored;  // what stored_samples made
};

[[nodiscard]] ExrChannels frame_channels(const FrameImage& image);

// A channel's file samples from `width` of its source samples side by side (4-byte
// aligned): the source itself for a Stored channel, else converted into `out`.
// Returns where they are.
[[nodiscard]] const std::uint8_t* file_samples(ExrSource source, const std::uint8_t* values, int width,
                                               std::uint8_t* out);

// Line y of a channel as the file stores it (width samples, little-endian) into out.
void file_line(const ExrChannel& channel, int width, int y, std::uint8_t* out);

// Every channel made Stored (its file samples computed into channels.stored), for a
// writer that takes samples as they are (OpenEXR's C++ library).
void stored_samples(ExrChannels& channels, int width, int height);

// FrameImage matrices are column-vector (p' = M p), row-major; the file's are Imath's
// row-vector ones (p' = p M), so it holds the transpose, row-major, in float.
[[nodiscard]] inline std::array<float, 16> file_matrix(const std::array<double, 16>& m) {
  std::array<float, 16> out{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) out[i * 4 + j] = static_cast<float>(m[j * 4 + i]);
  return out;
}

}  // namespace shardkit::io::detail
