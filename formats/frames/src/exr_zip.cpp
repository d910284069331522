// ZIP and ZIPS frames through OpenEXR's core API, deflated by libdeflate.
//
// Why not OpenEXR's own ZIP: Debian 12's OpenEXR 3.1 deflates with zlib, and at level 1
// on these blocks libdeflate 1.14 does the same deflate 1.8 times as fast with a
// slightly smaller output (docs/performance.md); OpenEXR 3.2 moved its ZIP to libdeflate
// for that reason. A ZIP block is OpenEXR's format (its file-layout document and
// ImfZip.cpp): the block's lines packed line by line, channel by channel in name order,
// little-endian; the bytes split into the even ones, then the odd ones; each byte then
// replaced by its difference from the one before, plus 128; then zlib-wrapped deflate.
// A block that would not shrink is stored packed, which readers recognise by its size.
// OpenEXR's core writes the header, the blocks and the offset table.
#include "exr_zip.h"

#include <libdeflate.h>
#include <openexr.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <new>
#include <stdexcept>
#include <string>

#include "shardkit/parallel.h"

namespace shardkit::io::detail {
namespace {

static_assert(std::endian::native == std::endian::little, "EXR samples are little-endian");

void check(exr_result_t result, const char* what) {
  if (result != EXR_ERR_SUCCESS)
    throw std::runtime_error(std::string("OpenEXR could not ") + what + ": " + exr_get_default_error_message(result));
}

std::int64_t write_to_memory(exr_const_context_t, void* user, const void* buffer, std::uint64_t size,
                             std::uint64_t offset, exr_stream_error_func_ptr_t) {
  auto& bytes = *static_cast<std::vector<std::uint8_t>*>(user);
  if (offset + size > bytes.size()) bytes.resize(offset + size);
  std::memcpy(bytes.data() + offset, buffer, size);
  return static_cast<std::int64_t>(size);
}

void no_message(exr_const_context_t, exr_result_t, const char*) {}  // failures come back as codes

struct Writer {
  exr_context_t context = nullptr;
  ~Writer() {
    if (context) exr_finish(&context);
  }
};

exr_pixel_type_t core_type(ExrSample s) {
  return s == ExrSample::Half ? EXR_PIXEL_HALF : s == ExrSample::Float ? EXR_PIXEL_FLOAT : EXR_PIXEL_UINT;
}

exr_attr_m44f_t core_matrix(const std::array<double, 16>& m) {
  const std::array<float, 16> f = file_matrix(m);
  exr_attr_m44f_t out;
  std::copy(f.begin(), f.end(), out.m);
  return out;
}

// One line of a channel: `width` samples of N bytes, `stride` bytes apart.
template <std::size_t N>
std::uint8_t* gather(const std::uint8_t* from, std::size_t stride, int width, std::uint8_t* out) {
  for (int x = 0; x < width; ++x, out += N, from += stride) std::memcpy(out, from, N);
  return out;
}

// Lines [y0, y1) as OpenEXR stores them: line by line, channel by channel.
void pack(const std::vector<const ExrChannel*>& sorted, int width, int y0, int y1, std::uint8_t* out) {
  for (int y = y0; y < y1; ++y)
    for (const ExrChannel* c : sorted) {
      const std::uint8_t* from = c->first + std::size_t(y) * std::size_t(width) * c->pixel_stride;
      out = c->sample == ExrSample::Half ? gather<2>(from, c->pixel_stride, width, out)
                                         : gather<4>(from, c->pixel_stride, width, out);
    }
}

// OpenEXR's ZIP predictor: the even bytes first, then the odd ones, each stored as its
// difference from the byte before it in that order, plus 128. Written in one pass: the
// byte before an even byte 2k is 2k - 2, before odd byte 2k + 1 it is 2k - 1, and
// before the first odd byte it is the last even one. n is even and at least 2 (every
// sample is 2 or 4 bytes).
void reorder_and_predict(const std::uint8_t* raw, std::size_t n, std::uint8_t* out) {
  const std::size_t half = n / 2;
  out[0] = raw[0];
  for (std::size_t k = 1; k < half; ++k) out[k] = static_cast<std::uint8_t>(raw[2 * k] - raw[2 * k - 2] + 128);
  out[half] = static_cast<std::uint8_t>(raw[1] - raw[n - 2] + 128);
  for (std::size_t k = 1; k < half; ++k) out[half + k] = static_cast<std::uint8_t>(raw[2 * k + 1] - raw[2 * k - 1] + 128);
}

struct Compressor {
  libdeflate_compressor* c = libdeflate_alloc_compressor(1);  // level 1, as the C++ path's zlib
  ~Compressor() { libdeflate_free_compressor(c); }
};

// One block's file bytes: packed, then deflated unless that would not shrink it. The
// scratch buffers are the caller's, reused from block to block.
struct BlockEncoder {
  Compressor compressor;
  std::vector<std::uint8_t> packed, predicted, deflated;

  std::vector<std::uint8_t> encode(const std::vector<const ExrChannel*>& sorted, int width, int y0, int y1) {
    std::size_t line = 0;
    for (const ExrChannel* c : sorted) line += sample_bytes(c->sample) * std::size_t(width);
    const std::size_t n = line * std::size_t(y1 - y0);
    if (packed.size() < n) packed.resize(n), predicted.resize(n), deflated.resize(n);
    pack(sorted, width, y0, y1, packed.data());
    reorder_and_predict(packed.data(), n, predicted.data());
    const std::size_t size = libdeflate_zlib_compress(compressor.c, predicted.data(), n, deflated.data(), n - 1);
    if (size == 0) return {packed.begin(), packed.begin() + std::ptrdiff_t(n)};  // would not shrink
    return {deflated.begin(), deflated.begin() + std::ptrdiff_t(size)};
  }
};

}  // namespace

std::vector<std::uint8_t> encode_zip_exr(const FrameImage& im, const ExrChannels& channels, bool one_line,
                                         unsigned threads) {
  std::vector<std::uint8_t> bytes;
  exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
  init.user_data = &bytes;
  init.write_fn = write_to_memory;
  init.error_handler_fn = no_message;
  Writer writer;
  check(exr_start_write(&writer.context, "frame", EXR_WRITE_FILE_DIRECTLY, &init), "start a file");
  exr_context_t f = writer.context;
  int part = 0;
  check(exr_add_part(f, nullptr, EXR_STORAGE_SCANLINE, &part), "add its part");
  check(exr_initialize_required_attr_simple(f, part, im.width, im.height,
                                            one_line ? EXR_COMPRESSION_ZIPS : EXR_COMPRESSION_ZIP),
        "set its required attributes");
  for (const ExrChannel& c : channels.list)
    check(exr_add_channel(f, part, c.name, core_type(c.sample), EXR_PERCEPTUALLY_LOGARITHMIC, 1, 1), "add a channel");
  const exr_attr_m44f_t to_camera = core_matrix(im.world_to_camera), to_ndc = core_matrix(im.world_to_ndc);
  check(exr_attr_set_m44f(f, part, "worldToCamera", &to_camera), "set worldToCamera");
  check(exr_attr_set_m44f(f, part, "worldToNDC", &to_ndc), "set worldToNDC");
  check(exr_attr_set_int(f, part, "frame", im.frame), "set frame");
  check(exr_attr_set_string(f, part, "software", im.software.c_str()), "set software");
  check(exr_write_header(f), "write the header");

  // The channels in the file's order (OpenEXR keeps its list sorted by name).
  const exr_attr_chlist_t* list = nullptr;
  check(exr_get_channels(f, part, &list), "list the channels");
  std::vector<const ExrChannel*> sorted;
  for (int i = 0; i < list->num_channels; ++i) {
    const char* name = list->entries[i].name.str;
    auto same = [&](const ExrChannel& c) { return std::strcmp(c.name, name) == 0; };
    sorted.push_back(&*std::find_if(channels.list.begin(), channels.list.end(), same));
  }

  // Blocks deflated on every thread (each on its own, so the bytes are the same for
  // any number), then written in order.
  const int lines = one_line ? 1 : 16;
  const std::size_t blocks = (std::size_t(im.height) + lines - 1) / lines;
  std::vector<std::vector<std::uint8_t>> encoded(blocks);
  Parallel(threads).for_blocks(blocks, one_line ? 64 : 4, [&](std::size_t begin, std::size_t end) {
    BlockEncoder encoder;
    if (!encoder.compressor.c) throw std::bad_alloc();
    for (std::size_t b = begin; b < end; ++b) {
      const int y0 = int(b) * lines, y1 = std::min(im.height, y0 + lines);
      encoded[b] = encoder.encode(sorted, im.width, y0, y1);
    }
  });
  for (std::size_t b = 0; b < blocks; ++b)
    check(exr_write_scanline_chunk(f, part, int(b) * lines, encoded[b].data(), encoded[b].size()), "write a block");
  writer.context = nullptr;
  check(exr_finish(&f), "finish the file");
  return bytes;
}

}  // namespace shardkit::io::detail
