// OpenEXR frames (layout in shardkit/io/exr.h). OpenEXR reports every failure by
// throwing, so each entry point runs its body inside guard(), which turns any
// exception into a one-line error naming the file. Files are built in memory
// (StdOSStream) and staged into an OutputSet (a temporary file, then a rename), so a
// failed write never leaves a partial file; reading parses the bytes from memory
// too, which keeps OpenEXR's own file-name messages out of ours.
#include "shardkit/io/exr.h"
#include "shardkit/guard.h"

#include "exr_channels.h"
#include "exr_header.h"
#include "exr_zip.h"
#include "half_floats.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>
#include <iterator>
#include <mutex>
#include <new>
#include <thread>
#include <string>
#include <utility>
#include <vector>

#include <Imath/half.h>
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfIntAttribute.h>
#include <ImfOutputFile.h>
#include <ImfStandardAttributes.h>
#include <ImfStdIO.h>
#include <ImfStringAttribute.h>
#include <ImfThreading.h>

#include "shardkit/io/output_set.h"
#include "shardkit/io/read_file.h"

namespace shardkit::io {
namespace {

constexpr const char* kRgba[4] = {"R", "G", "B", "A"};
constexpr const char* kNormal[3] = {"N.X", "N.Y", "N.Z"};
constexpr const char* kPosition[3] = {"P.X", "P.Y", "P.Z"};
constexpr const char* kVector[4] = {"Vector.X", "Vector.Y", "Vector.Z", "Vector.W"};
// Nuke's motion layers: forward is the Vector pass's Z, W (to the next frame), backward
// its X, Y turned around (toward the previous frame).
constexpr const char* kForward[2] = {"forward.u", "forward.v"};
constexpr const char* kBackward[2] = {"backward.u", "backward.v"};
constexpr std::int64_t kMaxPixels = std::int64_t{1} << 28;  // 16k x 16k: beyond that, a bad header


// FrameImage matrices are column-vector (p' = M p), row-major; Imath's are row-vector
// (p' = p M), so the same transform is the transpose.
Imath::M44f to_imath(const std::array<double, 16>& m) {
  const std::array<float, 16> f = detail::file_matrix(m);
  return Imath::M44f(f[0], f[1], f[2], f[3], f[4], f[5], f[6], f[7], f[8], f[9], f[10], f[11], f[12], f[13], f[14], f[15]);
}

std::array<double, 16> from_imath(const Imath::M44f& m) {
  std::array<double, 16> out{};
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) out[j * 4 + i] = m[i][j];
  }
  return out;
}

// ---------------------------------------------------------------------------------------
// Writing.

// OpenEXR's global thread pool, sized once: by set_exr_threads, or else `fallback`.
int start_exr_threads(unsigned fallback) {
  static std::once_flag pool;
  static int size = 0;
  std::call_once(pool, [fallback] {
    size = int(std::max(1u, fallback));
    Imf::setGlobalThreadCount(size);
  });
  return size;
}

Status check_sizes(const FrameImage& im) {
  if (im.width <= 0 || im.height <= 0 || std::int64_t(im.width) * im.height > kMaxPixels) {
    return internal_error("EXR frame has an invalid size " + std::to_string(im.width) + "x" +
                          std::to_string(im.height));
  }
  if (!arrays_fit(im)) {
    return internal_error("EXR frame: a channel array does not match " + std::to_string(im.width) +
                          "x" + std::to_string(im.height));
  }
  bool any = !im.id.empty();
  for (const FloatChannelGroup& g : kFloatChannelGroups) any = any || !(im.*g.array).empty();
  if (!any) {
    return internal_error("EXR frame has no channels");
  }
  return {};
}

constexpr std::pair<ExrCompression, Imf::Compression> kCompressions[] = {
    {ExrCompression::Zip, Imf::ZIP_COMPRESSION},   {ExrCompression::Zips, Imf::ZIPS_COMPRESSION},
    {ExrCompression::Piz, Imf::PIZ_COMPRESSION},   {ExrCompression::Rle, Imf::RLE_COMPRESSION},
    {ExrCompression::None, Imf::NO_COMPRESSION},   {ExrCompression::Dwaa, Imf::DWAA_COMPRESSION}};
constexpr const char* kCompressionNames[] = {"zip", "zips", "piz", "rle", "none", "dwaa"};

Imf::Header make_header(const FrameImage& im, ExrCompression compression) {
  Imf::Header header(im.width, im.height);
  header.compression() = kCompressions[int(compression)].second;
  // (ZIP and ZIPS are written by exr_zip.cpp, at deflate level 1.)
  header.lineOrder() = Imf::INCREASING_Y;
  Imf::addWorldToCamera(header, to_imath(im.world_to_camera));
  Imf::addWorldToNDC(header, to_imath(im.world_to_ndc));
  header.insert("frame", Imf::IntAttribute(im.frame));
  header.insert("software", Imf::StringAttribute(im.software));
  return header;
}

}  // namespace

detail::ExrChannels detail::frame_channels(const FrameImage& im) {
  ExrChannels out;
  // Channels names[0..n) from components first_component.. of `pixels`' pixel_floats-float pixels.
  auto add = [&](const char* const* names, int n, ExrSample sample, const float* pixels, int pixel_floats,
                 int first_component = 0, ExrSource source = ExrSource::Stored) {
    for (int c = 0; c < n; ++c) {
      const int component = first_component + c;
      out.list.push_back({names[c], sample, reinterpret_cast<const std::uint8_t*>(pixels + component),
                          std::size_t(pixel_floats) * sizeof(float), source, component});
    }
  };
  if (!im.rgba.empty()) add(kRgba, 4, ExrSample::Half, im.rgba.data(), 4, 0, ExrSource::Halved);
  if (!im.depth.empty()) {
    static constexpr const char* z[1] = {"Z"};
    add(z, 1, ExrSample::Float, im.depth.data(), 1);
  }
  if (!im.normal.empty()) add(kNormal, 3, ExrSample::Half, im.normal.data(), 3, 0, ExrSource::Halved);
  if (!im.position.empty()) add(kPosition, 3, ExrSample::Float, im.position.data(), 3);
  if (!im.motion.empty()) {
    add(kVector, 4, ExrSample::Float, im.motion.data(), 4);
    add(kForward, 2, ExrSample::Float, im.motion.data(), 4, 2);
    add(kBackward, 2, ExrSample::Float, im.motion.data(), 4, 0, ExrSource::Negated);
  }
  if (!im.id.empty()) {
    static constexpr const char* id[1] = {"id"};
    out.list.push_back({id[0], ExrSample::Uint, reinterpret_cast<const std::uint8_t*>(im.id.data()),
                        sizeof(std::uint32_t)});
  }
  return out;
}

const std::uint8_t* detail::file_samples(ExrSource source, const std::uint8_t* values, int width,
                                         std::uint8_t* out) {
  switch (source) {
    case ExrSource::Stored:
      return values;
    case ExrSource::Halved: {
      constexpr int kChunk = 256;
      std::uint16_t halves[kChunk];  // converted a chunk at a time: `out` need not be aligned
      for (int x = 0; x < width; x += kChunk) {
        const int n = std::min(kChunk, width - x);
        floats_to_halves(reinterpret_cast<const float*>(values) + x, std::size_t(n), halves);
        std::memcpy(out + 2 * std::size_t(x), halves, 2 * std::size_t(n));
      }
      return out;
    }
    case ExrSource::Negated:
      for (int x = 0; x < width; ++x) {
        std::uint32_t bits;
        std::memcpy(&bits, values + 4 * std::size_t(x), 4);
        bits ^= 0x80000000u;  // IEEE negation is the sign bit alone, for every value
        std::memcpy(out + 4 * std::size_t(x), &bits, 4);
      }
      return out;
  }
  return out;
}

void detail::file_line(const ExrChannel& c, int width, int y, std::uint8_t* out) {
  const std::uint8_t* from = c.first + std::size_t(y) * std::size_t(width) * c.pixel_stride;
  // The source samples gathered side by side: straight into `out` when they are the
  // file's, else into this thread's scratch to be converted from.
  const std::size_t bytes = c.source == ExrSource::Stored ? sample_bytes(c.sample) : 4;
  thread_local std::vector<std::uint32_t> scratch;
  std::uint8_t* gathered = out;
  if (c.source != ExrSource::Stored) {
    scratch.resize(std::size_t(width));
    gathered = reinterpret_cast<std::uint8_t*>(scratch.data());
  }
  for (int x = 0; x < width; ++x, from += c.pixel_stride) std::memcpy(gathered + x * bytes, from, bytes);
  if (c.source != ExrSource::Stored) (void)file_samples(c.source, gathered, width, out);
}

void detail::stored_samples(ExrChannels& channels, int width, int height) {
  for (ExrChannel& c : channels.list) {
    if (c.source == ExrSource::Stored) continue;
    const std::size_t line = sample_bytes(c.sample) * std::size_t(width);
    std::vector<std::uint8_t>& samples = channels.stored.emplace_back(line * std::size_t(height));
    for (int y = 0; y < height; ++y) file_line(c, width, y, samples.data() + std::size_t(y) * line);
    c = {c.name, c.sample, samples.data(), sample_bytes(c.sample)};
  }
}

namespace {

Imf::PixelType imf_type(detail::ExrSample s) {
  return s == detail::ExrSample::Half ? Imf::HALF : s == detail::ExrSample::Float ? Imf::FLOAT : Imf::UINT;
}

std::vector<std::uint8_t> encode_unchecked(const FrameImage& im, ExrCompression compression) {
  const int threads = start_exr_threads(2);
  detail::ExrChannels channels = detail::frame_channels(im);
  if (compression == ExrCompression::Zip || compression == ExrCompression::Zips)
    return detail::encode_zip_exr(im, channels, compression == ExrCompression::Zips, unsigned(threads));
  detail::stored_samples(channels, im.width, im.height);
  Imf::Header header = make_header(im, compression);
  Imf::FrameBuffer fb;
  for (const detail::ExrChannel& c : channels.list) {
    header.channels().insert(c.name, Imf::Channel(imf_type(c.sample)));
    // OpenEXR's Slice takes a mutable pointer even for writing; nothing is written to it.
    char* first = const_cast<char*>(reinterpret_cast<const char*>(c.first));
    fb.insert(c.name, Imf::Slice(imf_type(c.sample), first, c.pixel_stride, c.pixel_stride * std::size_t(im.width)));
  }
  Imf::StdOSStream out;
  {
    // Every compression works on blocks of lines on their own, so any number of
    // threads writes the same bytes as one.
    Imf::OutputFile file(out, header, threads);
    file.setFrameBuffer(fb);
    file.writePixels(im.height);
  }  // the destructor finishes the file (line offset table)
  const std::string bytes = out.str();
  return {bytes.begin(), bytes.end()};
}

// ---------------------------------------------------------------------------------------
// Reading.

bool has_any(const Imf::ChannelList& channels, const char* const* names, int n) {
  for (int i = 0; i < n; ++i) {
    if (channels.findChannel(names[i])) return true;
  }
  return false;
}

// Interleaved float channels: a missing one reads as `fill[c]` (OpenEXR fills it).
void read_float_group(Imf::FrameBuffer& fb, const Imath::Box2i& window, const char* const* names,
                      int components, const float* fill, std::vector<float>& out,
                      std::size_t pixels) {
  out.assign(pixels * components, 0.0f);
  const std::size_t xs = sizeof(float) * components;
  const std::size_t ys = xs * std::size_t(window.max.x - window.min.x + 1);
  for (int c = 0; c < components; ++c) {
    fb.insert(names[c], Imf::Slice::Make(Imf::FLOAT, out.data() + c, window, xs, ys, 1, 1, fill[c]));
  }
}

template <class T>
const T* attribute(const Imf::Header& header, const char* name) {
  return header.findTypedAttribute<T>(name);
}

void read_attributes(const Imf::Header& header, FrameImage& im) {
  if (Imf::hasWorldToCamera(header)) im.world_to_camera = from_imath(Imf::worldToCamera(header));
  if (Imf::hasWorldToNDC(header)) im.world_to_ndc = from_imath(Imf::worldToNDC(header));
  if (const auto* f = attribute<Imf::IntAttribute>(header, "frame")) im.frame = f->value();
  if (const auto* s = attribute<Imf::StringAttribute>(header, "software")) im.software = s->value();
}

Result<FrameImage> decode_unchecked(const std::vector<std::uint8_t>& bytes, const std::string& name) {
  if (Status s = detail::check_exr_header(bytes, name); !s) return s.error();
  Imf::StdISStream in;
  in.str(std::string(bytes.begin(), bytes.end()));
  Imf::InputFile file(in);
  const Imf::Header& header = file.header();
  const Imath::Box2i window = header.dataWindow();
  const std::int64_t w = std::int64_t(window.max.x) - window.min.x + 1;
  const std::int64_t h = std::int64_t(window.max.y) - window.min.y + 1;
  if (w <= 0 || h <= 0 || w * h > kMaxPixels) {
    return input_error(name + ": EXR data window " + std::to_string(w) + "x" + std::to_string(h) +
                       " is empty or too large");
  }
  FrameImage im;
  im.width = static_cast<int>(w);
  im.height = static_cast<int>(h);
  read_attributes(header, im);
  const auto pixels = static_cast<std::size_t>(w * h);
  const Imf::ChannelList& channels = header.channels();
  Imf::FrameBuffer fb;
  if (has_any(channels, kRgba, 4)) {
    const float fill[4] = {0, 0, 0, 1};
    read_float_group(fb, window, kRgba, 4, fill, im.rgba, pixels);
  }
  if (channels.findChannel("Z")) {
    const char* z[1] = {"Z"};
    const float fill[1] = {0};
    read_float_group(fb, window, z, 1, fill, im.depth, pixels);
  }
  if (has_any(channels, kNormal, 3)) {
    const float fill[3] = {0, 0, 0};
    read_float_group(fb, window, kNormal, 3, fill, im.normal, pixels);
  }
  if (has_any(channels, kPosition, 3)) {
    const float fill[3] = {0, 0, 0};
    read_float_group(fb, window, kPosition, 3, fill, im.position, pixels);
  }
  if (has_any(channels, kVector, 4)) {  // forward and backward are copies of it
    const float fill[4] = {0, 0, 0, 0};
    read_float_group(fb, window, kVector, 4, fill, im.motion, pixels);
  }
  if (channels.findChannel("id")) {
    im.id.assign(pixels, 0);
    fb.insert("id", Imf::Slice::Make(Imf::UINT, im.id.data(), window, sizeof(std::uint32_t),
                                     sizeof(std::uint32_t) * std::size_t(w)));
  }
  file.setFrameBuffer(fb);
  file.readPixels(window.min.y, window.max.y);
  return im;
}

}  // namespace

void set_exr_threads(unsigned threads) {
  (void)start_exr_threads(threads != 0 ? threads : std::max(1u, std::thread::hardware_concurrency()));
}

bool parse_exr_compression(const std::string& name, ExrCompression& out) {
  for (int i = 0; i < int(std::size(kCompressionNames)); ++i)
    if (name == kCompressionNames[i]) return out = kCompressions[i].first, true;
  return false;
}

const char* exr_compression_name(ExrCompression compression) { return kCompressionNames[int(compression)]; }

Result<std::vector<std::uint8_t>> encode_exr(const FrameImage& image, ExrCompression compression) {
  return guard("EXR frame", "encoding", [&]() -> Result<std::vector<std::uint8_t>> {
    if (Status s = check_sizes(image); !s) return s.error();
    return encode_unchecked(image, compression);
  });
}

Status write_exr(const FrameImage& image, const std::string& path, OutputSet& outputs, ExrCompression compression) {
  Result<std::vector<std::uint8_t>> bytes = encode_exr(image, compression);
  if (!bytes) return Error{bytes.error().kind, path + ": " + bytes.error().message};
  return guard(path, "writing", [&] { return outputs.stage(path, *bytes); });
}

Status write_exr(const FrameImage& image, const std::string& path) {
  return write_alone([&](OutputSet& outputs) { return write_exr(image, path, outputs); });
}

Result<FrameImage> decode_exr(const std::vector<std::uint8_t>& bytes, const std::string& display_name) {
  // OpenEXR throws on damaged bytes: that is the file's fault, an input error.
  return guard(display_name, "reading EXR", [&] { return decode_unchecked(bytes, display_name); }, ErrorKind::Input);
}

Result<FrameImage> read_exr(const std::string& path) {
  return guard(path, "reading", [&]() -> Result<FrameImage> {
    std::vector<std::uint8_t> bytes;
    std::string why;
    if (!read_whole_file(path, bytes, why)) return input_error(path + ": cannot read: " + why);
    return decode_exr(bytes, path);
  });
}

}  // namespace shardkit::io
