// ZIP and ZIPS frames through OpenEXR's core API, deflated by ISA-L's igzip.
//
// Why not OpenEXR's own ZIP: Debian 12's OpenEXR 3.1 deflates with zlib, and zlib and
// libdeflate at level 1 run at 0.1 to 0.6 GB/s on these blocks whatever they hold; a
// 1080p frame with every AOV is 137 MB before compression, so the deflate was most of
// a frame. ISA-L's level 1 (Intel's hand-vectorised deflate) runs at several GB/s on
// runs of equal bytes (the background, after the predictor) and about 1 GB/s on
// noise; its files are 1 to 17% larger than libdeflate's (docs/design.md). A ZIP block
// is OpenEXR's format (its file-layout document and ImfZip.cpp): the block's lines
// packed line by line, channel by channel in name order, little-endian; the bytes split
// into the even ones, then the odd ones; each byte then replaced by its difference from
// the one before, plus 128; then zlib-wrapped deflate. A block that would not shrink is stored packed,
// which readers recognise by its size. OpenEXR's core writes the header, the blocks and
// the offset table.
#include "exr_zip.h"

#include <openexr.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <list>
#include <mutex>
#include <stdexcept>
#include <string>

#include "shardkit/parallel.h"
#include "zlib_level1.h"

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

// What OpenEXR's ZIP deflates, made as the block's lines are packed: the packed bytes
// split into the even ones (to `even`), then the odd ones (to `odd`, right after the
// last even one), each stored as its difference from the byte before it in that order,
// plus 128. Every sample is 2 or 4 bytes, so a line's byte 2k is even and 2k + 1 odd.
// The first byte has nothing before it: a `before` of 128 stores it as it is. The
// byte before the first odd one is the last even one, known once every line is in:
// finish() predicts that one. The runs are kept as what they are (Span), so that
// adler32() checksums them in closed form instead of reading them again: most of a
// frame's bytes are its background's.
class PredictedHalves {
  static void fill_pairs(std::uint8_t* out, std::uint8_t a, std::uint8_t b, std::size_t pairs) {
    for (std::size_t k = 0; k < pairs; ++k) out[2 * k] = a, out[2 * k + 1] = b;
  }


 public:
  // A stretch of one half: bytes as they are, one byte repeated, or a pair repeated.
  struct Span {
    enum Kind : std::uint8_t { Bytes, Fill, Pairs } kind;
    std::uint8_t a = 0, b = 0;
    std::size_t length = 0;  // bytes
  };
  using Spans = std::vector<Span>;

 private:
  static void extend(std::vector<Span>& spans, Span s) {
    if (s.length == 0) return;
    if (!spans.empty()) {
      Span& last = spans.back();
      if (last.kind == s.kind && last.a == s.a && last.b == s.b) {
        last.length += s.length;
        return;
      }
    }
    spans.push_back(s);
  }

  static std::uint32_t checksum(std::uint32_t adler, const std::uint8_t* begin, const std::vector<Span>& spans) {
    for (const Span& s : spans) {
      if (s.kind == Span::Bytes) adler = adler32_bytes(adler, begin, s.length);
      else if (s.kind == Span::Fill) adler = adler32_fill(adler, s.a, s.length);
      else adler = adler32_pairs(adler, s.a, s.b, s.length / 2);
      begin += s.length;
    }
    return adler;
  }

 public:
  // Into out[0, n), n the block's byte count.
  PredictedHalves(std::uint8_t* out, std::size_t n, std::vector<Span>& even_spans, std::vector<Span>& odd_spans)
      : even(out), odd(out + n / 2), first_even(out), first_odd(out + n / 2), even_spans(even_spans),
        odd_spans(odd_spans) {
    even_spans.clear(), odd_spans.clear();
  }

  // `bytes` packed bytes (an even number: a line, or a part of one), in a loop the
  // compiler vectorises.
  void add(const std::uint8_t* line, std::size_t bytes) {
    if (bytes == 0) return;
    if (odd == first_odd) first_odd_byte = line[1];
    const std::size_t pairs = bytes / 2;
    even[0] = static_cast<std::uint8_t>(line[0] - even_before + 128);
    odd[0] = static_cast<std::uint8_t>(line[1] - odd_before + 128);
    for (std::size_t k = 1; k < pairs; ++k) {
      even[k] = static_cast<std::uint8_t>(line[2 * k] - line[2 * k - 2] + 128);
      odd[k] = static_cast<std::uint8_t>(line[2 * k + 1] - line[2 * k - 1] + 128);
    }
    even_before = line[bytes - 2], odd_before = line[bytes - 1];
    even += pairs, odd += pairs;
    extend(even_spans, {Span::Bytes, 0, 0, pairs});
    extend(odd_spans, {Span::Bytes, 0, 0, pairs});
  }

  // `count` copies of one sample of `bytes` (2 or 4) bytes: the first as add() takes
  // it, the rest a fill, since each of their bytes is predicted from the same byte of
  // the copy before (for 4-byte samples the even and odd bytes alternate between the
  // sample's two pairs).
  void add_run(const std::uint8_t* sample, std::size_t bytes, std::size_t count) {
    if (count == 0) return;
    add(sample, bytes);
    const std::size_t rest = (count - 1) * (bytes / 2);
    if (bytes == 2) {
      std::memset(even, 128, rest);
      std::memset(odd, 128, rest);
      extend(even_spans, {Span::Fill, 128, 0, rest});
      extend(odd_spans, {Span::Fill, 128, 0, rest});
    } else {
      const std::uint8_t e0 = std::uint8_t(sample[0] - sample[2] + 128), e1 = std::uint8_t(sample[2] - sample[0] + 128);
      const std::uint8_t o0 = std::uint8_t(sample[1] - sample[3] + 128), o1 = std::uint8_t(sample[3] - sample[1] + 128);
      fill_pairs(even, e0, e1, rest / 2);
      fill_pairs(odd, o0, o1, rest / 2);
      extend(even_spans, e0 == e1 ? Span{Span::Fill, e0, 0, rest} : Span{Span::Pairs, e0, e1, rest});
      extend(odd_spans, o0 == o1 ? Span{Span::Fill, o0, 0, rest} : Span{Span::Pairs, o0, o1, rest});
    }
    even += rest, odd += rest;
  }

  void finish() { *first_odd = static_cast<std::uint8_t>(first_odd_byte - even_before + 128); }

  // The Adler-32 of the block's predicted bytes, after finish().
  std::uint32_t adler32() const { return checksum(checksum(1, first_even, even_spans), first_odd, odd_spans); }

 private:
  std::uint8_t* even;
  std::uint8_t* odd;
  std::uint8_t* const first_even;
  std::uint8_t* const first_odd;
  std::uint8_t even_before = 128, odd_before = 0, first_odd_byte = 0;
  std::vector<Span>& even_spans;
  std::vector<Span>& odd_spans;
};

// Pixels [first, end) of a row of k-value pixels (4-byte values) split into k planes
// of `width` (plane c holds every pixel's value c): one pass over a line where
// gathering each channel on its own would read it k times.
[[gnu::always_inline]] inline void split_planes(int k, const std::uint32_t* row, int first, int end, int width,
                                               std::uint32_t* planes) {
  for (int x = first; x < end; ++x)
    for (int c = 0; c < k; ++c) planes[std::size_t(c) * std::size_t(width) + std::size_t(x)] = row[x * k + c];
}

// The usual counts spelled out, so that each inlined copy has a constant k to unroll.
void deinterleave(int k, const std::uint32_t* row, int first, int end, int width, std::uint32_t* planes) {
  switch (k) {
    case 2: return split_planes(2, row, first, end, width, planes);
    case 3: return split_planes(3, row, first, end, width, planes);
    case 4: return split_planes(4, row, first, end, width, planes);
    default: return split_planes(k, row, first, end, width, planes);
  }
}

constexpr std::size_t kScanChunk = 64;  // words compared by one memcmp, which runs at memory speed

// How many pixels a row of `width` k-value pixels starts with that equal its first,
// bit for bit (each word compared with the same word of the pixel before), its first
// `known` pixels being known to.
int leading_copies(const std::uint32_t* row, int k, int width, int known = 1) {
  const std::size_t words = std::size_t(width) * std::size_t(k), step = std::size_t(k);
  std::size_t j = std::size_t(std::max(known, 1)) * step;
  while (j + kScanChunk <= words && std::memcmp(row + j, row + j - step, kScanChunk * 4) == 0) j += kScanChunk;
  while (j < words && row[j] == row[j - step]) ++j;
  return int(j / step);
}

// How many pixels the row ends with that equal its last, among those after the first
// `lead` (which the last is not one of), the pixels from `known` on being known to.
int trailing_copies(const std::uint32_t* row, int k, int width, int lead, int known) {
  const std::size_t step = std::size_t(k), stop = std::size_t(lead) * step;
  // Words [i, end) are copies of the last pixel.
  std::size_t i = std::max(stop, std::size_t(std::min(known, width - 1)) * step);
  while (i >= stop + kScanChunk && std::memcmp(row + i - kScanChunk, row + i - kScanChunk + step, kScanChunk * 4) == 0)
    i -= kScanChunk;
  while (i > stop && row[i - 1] == row[i - 1 + step]) --i;
  return width - int((i + step - 1) / step);
}

// Whether a channel's source is 4-byte values, which LineSources splits into planes
// (a Half source is one only the C++ writer's stored_samples makes).
bool planar(const ExrChannel& c) {
  return c.pixel_stride % 4 == 0 && (c.source != ExrSource::Stored || c.sample != ExrSample::Half);
}

// One channel's line as the file stores it, in three parts: `lead` copies of the
// sample `head`, the `count` samples at `middle`, then `trail` copies of `tail`. The
// copies are a frame's background as a rule, and the block encoder predicts them
// without making them (PredictedHalves::add_run).
struct LineParts {
  std::array<std::uint8_t, 4> head{}, tail{};
  int lead = 0, count = 0, trail = 0;
  const std::uint8_t* middle = nullptr;

  // The whole line onto `out`, for a block stored packed.
  void append_to(std::vector<std::uint8_t>& out, std::size_t sample) const {
    for (int x = 0; x < lead; ++x) out.insert(out.end(), head.begin(), head.begin() + std::ptrdiff_t(sample));
    out.insert(out.end(), middle, middle + std::size_t(count) * sample);
    for (int x = 0; x < trail; ++x) out.insert(out.end(), tail.begin(), tail.begin() + std::ptrdiff_t(sample));
  }
};

// What FrameImage::background tells of a line: its first `lead` pixels are copies of
// its first, the pixels from `trail_from` on copies of its last (a whole line outside
// the rectangle: lead = width).
struct KnownCopies {
  int lead = 1, trail_from = 0;
};

KnownCopies known_copies(const BackgroundOutside& b, int width, int y) {
  if (!b.known) return {1, width - 1};
  if (b.x0 >= b.x1 || y < b.y0 || y >= b.y1) return {width, width - 1};
  return {std::max(b.x0, 1), std::min(b.x1, width - 1)};
}

// The channels' lines as a block packs them, each source's pixels split into planes
// once a line (colour's four channels, P's three, the Vector pass's eight with Nuke's
// layers) and each channel's file samples made from its plane. The pixels a source's
// line starts and ends with that equal its first and its last are not split or
// converted: they come back as runs (LineParts). A channel whose source is not 4-byte
// values goes through file_line.
class LineSources {
 public:
  LineSources(const std::vector<const ExrChannel*>& sorted, int width, const BackgroundOutside& background)
      : width_(width), background_(background) {
    for (const ExrChannel* c : sorted) {
      const bool split = planar(*c);
      const std::uint8_t* pixels = c->first - 4 * c->component;
      auto same = [&](const Source& s) { return s.pixels == pixels; };
      auto it = std::find_if(sources_.begin(), sources_.end(), same);
      if (split && it == sources_.end()) it = sources_.insert(sources_.end(), {pixels, int(c->pixel_stride / 4)});
      source_of_.push_back(split ? int(it - sources_.begin()) : -1);
    }
    line_.resize(4 * std::size_t(width));
  }

  // Channel i's (in `sorted` order) line y, as the file stores it; valid until the next call.
  LineParts line(std::size_t i, const ExrChannel& c, int y) {
    LineParts p;
    if (source_of_[i] < 0) {
      file_line(c, width_, y, line_.data());
      p.count = width_, p.middle = line_.data();
      return p;
    }
    Source& s = sources_[std::size_t(source_of_[i])];
    const std::uint32_t* plane = planes(s, y) + std::size_t(c.component) * width_;
    p.lead = s.lead, p.trail = s.trail, p.count = width_ - s.lead - s.trail;
    const std::size_t bytes = sample_bytes(c.sample);
    auto one_sample = [&](int x, std::array<std::uint8_t, 4>& out) {
      const auto* value = reinterpret_cast<const std::uint8_t*>(s.row + std::size_t(x) * s.values + c.component);
      std::memcpy(out.data(), file_samples(c.source, value, 1, out.data()), bytes);
    };
    if (p.lead > 0) one_sample(0, p.head);
    if (p.trail > 0) one_sample(width_ - 1, p.tail);
    p.middle = file_samples(c.source, reinterpret_cast<const std::uint8_t*>(plane + p.lead), p.count, line_.data());
    return p;
  }

 private:
  struct Source {
    const std::uint8_t* pixels;
    int values;                           // 4-byte values a pixel
    std::vector<std::uint32_t> planes{};  // `values` planes of width, made between lead and trail
    int line = -1;                        // the line they hold, -1 none
    const std::uint32_t* row = nullptr;   // that line's pixels
    int lead = 0, trail = 0;              // its first and last pixels' copies at either end
  };
  int width_;
  const BackgroundOutside& background_;  // where the lines are known to be copies
  std::vector<Source> sources_;
  std::vector<int> source_of_;  // per channel, index into sources_ or -1
  std::vector<std::uint8_t> line_;

  const std::uint32_t* planes(Source& s, int y) {
    if (s.line != y) {
      s.line = y;
      s.row = reinterpret_cast<const std::uint32_t*>(s.pixels) + std::size_t(y) * width_ * s.values;
      const KnownCopies known = known_copies(background_, width_, y);
      s.lead = leading_copies(s.row, s.values, width_, known.lead);
      s.trail = s.lead < width_ ? trailing_copies(s.row, s.values, width_, s.lead, known.trail_from) : 0;
      if (s.values > 1) {
        s.planes.resize(std::size_t(s.values) * width_);
        deinterleave(s.values, s.row, s.lead, width_ - s.trail, width_, s.planes.data());
      }
    }
    return s.values > 1 ? s.planes.data() : s.row;
  }
};

// One block's file bytes: packed, then deflated unless that would not shrink it. Each
// thread keeps one (see encoder_of_this_thread), so its buffers are allocated and their
// pages mapped once, not for every block.
class BlockEncoder {
 public:
  std::vector<std::uint8_t> encode(const std::vector<const ExrChannel*>& sorted, int width, int y0, int y1,
                                   const BackgroundOutside& background) {
    std::size_t line = 0;
    for (const ExrChannel* c : sorted) line += sample_bytes(c->sample) * std::size_t(width);
    const std::size_t n = line * std::size_t(y1 - y0);
    if (predicted_.size() < n) predicted_.resize(n), deflated_.resize(n);
    LineSources sources(sorted, width, background);
    PredictedHalves halves(predicted_.data(), n, even_spans_, odd_spans_);
    for_each_line(sources, sorted, y0, y1, [&](const LineParts& p, std::size_t sample) {
      halves.add_run(p.head.data(), sample, std::size_t(p.lead));
      halves.add(p.middle, std::size_t(p.count) * sample);
      halves.add_run(p.tail.data(), sample, std::size_t(p.trail));
    });
    halves.finish();
    if (const std::size_t size = deflate(n, halves.adler32()); size > 0)
      return {deflated_.begin(), deflated_.begin() + std::ptrdiff_t(size)};
    std::vector<std::uint8_t> packed;  // would not shrink: stored packed
    packed.reserve(n);
    for_each_line(sources, sorted, y0, y1,
                  [&](const LineParts& p, std::size_t sample) { p.append_to(packed, sample); });
    return packed;
  }

 private:
  std::vector<std::uint8_t> predicted_, deflated_;
  PredictedHalves::Spans even_spans_, odd_spans_;  // kept, as the buffers are

  // take(parts, sample bytes) for each channel's line of [y0, y1), in the file's order.
  template <class Take>
  static void for_each_line(LineSources& sources, const std::vector<const ExrChannel*>& sorted, int y0, int y1,
                            Take take) {
    for (int y = y0; y < y1; ++y)
      for (std::size_t i = 0; i < sorted.size(); ++i)
        take(sources.line(i, *sorted[i], y), sample_bytes(sorted[i]->sample));
  }
  std::vector<std::uint8_t> scratch_ = zlib_level1_scratch();

  // The zlib stream of predicted_[0, n), whose Adler-32 is `adler`, into deflated_ when
  // it is shorter than n; else 0.
  std::size_t deflate(std::size_t n, std::uint32_t adler) {
    return zlib_level1(predicted_.data(), n, adler, deflated_.data(), n - 1, scratch_);
  }
};

// Whether lines [y0, y1) of every channel's source are one pixel repeated (as a
// frame's background above and below what is drawn is); if so, `key` gets each
// source's pixel, which with the line count decides the block's bytes. Lines that
// `background` says are wholly background are not compared.
bool uniform_block(const std::vector<const ExrChannel*>& sorted, int width, int y0, int y1,
                   const BackgroundOutside& background, std::vector<std::uint32_t>& key) {
  bool known = true;
  for (int y = y0; y < y1; ++y) known = known && known_copies(background, width, y).lead == width;
  key.clear();
  std::vector<const std::uint8_t*> seen;
  for (const ExrChannel* c : sorted) {
    if (!planar(*c)) return false;
    const std::uint8_t* pixels = c->first - 4 * c->component;
    if (std::find(seen.begin(), seen.end(), pixels) != seen.end()) continue;
    seen.push_back(pixels);
    const int k = int(c->pixel_stride / 4);
    const std::size_t line_words = std::size_t(width) * std::size_t(k);
    const auto* first = reinterpret_cast<const std::uint32_t*>(pixels) + std::size_t(y0) * line_words;
    if (!known) {
      if (leading_copies(first, k, width) != width) return false;
      for (int y = y0 + 1; y < y1; ++y)
        if (std::memcmp(first + std::size_t(y - y0) * line_words, first, line_words * 4) != 0) return false;
    }
    key.insert(key.end(), first, first + k);
  }
  key.push_back(std::uint32_t(y1 - y0));
  return true;
}

// The bytes of the uniform blocks of one frame met so far, by key (uniform_block):
// each distinct one is deflated once, whichever thread meets it first.
class UniformBlocks {
 public:
  const std::vector<std::uint8_t>* find(const std::vector<std::uint32_t>& key) {
    std::lock_guard lock(mutex_);
    for (const auto& [k, bytes] : blocks_)
      if (k == key) return &bytes;
    return nullptr;
  }
  void add(const std::vector<std::uint32_t>& key, const std::vector<std::uint8_t>& bytes) {
    std::lock_guard lock(mutex_);
    blocks_.emplace_back(key, bytes);  // a list: its elements stay where find() pointed
  }

 private:
  std::mutex mutex_;
  std::list<std::pair<std::vector<std::uint32_t>, std::vector<std::uint8_t>>> blocks_;
};

BlockEncoder& encoder_of_this_thread() {
  thread_local BlockEncoder encoder;
  return encoder;
}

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
  UniformBlocks uniform;
  Parallel(threads).for_blocks(blocks, one_line ? 64 : 4, [&](std::size_t begin, std::size_t end) {
    BlockEncoder& encoder = encoder_of_this_thread();
    std::vector<std::uint32_t> key;
    for (std::size_t b = begin; b < end; ++b) {
      const int y0 = int(b) * lines, y1 = std::min(im.height, y0 + lines);
      const bool is_uniform = uniform_block(sorted, im.width, y0, y1, im.background, key);
      if (const std::vector<std::uint8_t>* same = is_uniform ? uniform.find(key) : nullptr) {
        encoded[b] = *same;
        continue;
      }
      encoded[b] = encoder.encode(sorted, im.width, y0, y1, im.background);
      if (is_uniform) uniform.add(key, encoded[b]);
    }
  });
  std::size_t total = bytes.size() + 16 * blocks;  // each block's y and size, its offset-table entry
  for (const std::vector<std::uint8_t>& block : encoded) total += block.size();
  bytes.reserve(total);  // one allocation, not a copy each time the file outgrows it
  for (std::size_t b = 0; b < blocks; ++b)
    check(exr_write_scanline_chunk(f, part, int(b) * lines, encoded[b].data(), encoded[b].size()), "write a block");
  writer.context = nullptr;
  check(exr_finish(&f), "finish the file");
  return bytes;
}

}  // namespace shardkit::io::detail
