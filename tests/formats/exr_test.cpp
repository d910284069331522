// Tests for the image files render writes and reads: EXR round trips (bit-exact, half
// rounding for colour), the header attributes, atomic writes, errors; PNG previews
// (sRGB, straight alpha, determinism) decoded back with stb through decode_image.
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <Imath/half.h>
#include <ImfFrameBuffer.h>
#include <ImfInputFile.h>
#include <ImfStdIO.h>
#include <gtest/gtest.h>

#include "gltf_validator.h"
#include "parts_fixture.h"
#include "shardkit/io/decode_image.h"
#include "shardkit/io/exr.h"
#include "shardkit/io/png_preview.h"
#include "exr_channels.h"  // white-box: the ZIP writer itself
#include "exr_zip.h"

namespace shardkit::io {
namespace {

using test::test_output_dir;
namespace fs = std::filesystem;

constexpr float kInf = std::numeric_limits<float>::infinity();

// 3x2, every channel, values that half cannot hold exactly.
FrameImage make_frame() {
  FrameImage im;
  im.width = 3;
  im.height = 2;
  for (int i = 0; i < 6; ++i) {
    im.rgba.insert(im.rgba.end(), {0.1f * i, 1.0f / 3.0f, 2.5f + i, i % 2 ? 1.0f : 0.0f});
    im.depth.push_back(i == 5 ? kInf : 1.0f / 7.0f + i);
    im.normal.insert(im.normal.end(), {0.6f, -0.8f, 1e-8f * i});
    im.position.insert(im.position.end(), {1.0f / 3.0f + i, -1e7f * i, 1e-30f * i});
    im.motion.insert(im.motion.end(), {0.25f + i, -1.5f * i, 1.0f / 3.0f, -7.0f / 3.0f * i});
    im.id.push_back(i == 5 ? 0u : 0xFFFFFFF0u + i);
  }
  im.world_to_camera = {1, 0, 0, 0.5, 0, 0, -1, 2, 0, 1, 0, -3, 0, 0, 0, 1};
  im.world_to_ndc = {2, 0, 0, 0, 0, 3, 0, 0, 0, 0, -1.25f, -0.25f, 0, 0, -1, 0};
  im.frame = 42;
  im.software = "shardkit render 0.1.0";
  return im;
}

float half_of(float v) { return float(Imath::half(v)); }

FrameImage read_back(const std::string& path) {
  Result<FrameImage> back = read_exr(path);
  EXPECT_TRUE(back.ok()) << (back.ok() ? "" : back.error().message);
  return back.ok() ? *back : FrameImage{};
}

TEST(Exr, RoundTripIsBitExactWithHalfColourAndNormals) {
  const std::string path = test_output_dir("exr_round_trip") + "/frame.exr";
  const FrameImage im = make_frame();
  ASSERT_TRUE(write_exr(im, path).ok());
  const FrameImage back = read_back(path);
  ASSERT_EQ(back.width, 3);
  ASSERT_EQ(back.height, 2);
  ASSERT_EQ(back.rgba.size(), im.rgba.size());
  for (std::size_t i = 0; i < im.rgba.size(); ++i) EXPECT_EQ(back.rgba[i], half_of(im.rgba[i])) << i;
  EXPECT_NE(back.rgba[1], im.rgba[1]);  // 1/3 is not a half: the rounding is real
  EXPECT_EQ(back.depth, im.depth);
  ASSERT_EQ(back.normal.size(), im.normal.size());
  for (std::size_t i = 0; i < im.normal.size(); ++i) {
    EXPECT_EQ(back.normal[i], half_of(im.normal[i])) << i;
    EXPECT_NEAR(back.normal[i], im.normal[i], 2.5e-4) << i;  // what exr.h promises
  }
  EXPECT_EQ(back.position, im.position) << "P is float: exact";
  EXPECT_EQ(back.motion, im.motion) << "vectors are float: exact";
  EXPECT_EQ(back.id, im.id);
  EXPECT_EQ(back.world_to_camera, im.world_to_camera);
  EXPECT_EQ(back.world_to_ndc, im.world_to_ndc);
  EXPECT_EQ(back.frame, 42);
  EXPECT_EQ(back.software, "shardkit render 0.1.0");
}

TEST(Exr, OnlyPresentChannelsAreWritten) {
  const std::string dir = test_output_dir("exr_channels");
  FrameImage im = make_frame();
  im.normal.clear();
  im.rgba.clear();
  im.position.clear();
  im.motion.clear();
  ASSERT_TRUE(write_exr(im, dir + "/z_id.exr").ok());
  const FrameImage back = read_back(dir + "/z_id.exr");
  EXPECT_TRUE(back.rgba.empty());
  EXPECT_TRUE(back.normal.empty());
  EXPECT_TRUE(back.position.empty());
  EXPECT_TRUE(back.motion.empty());
  EXPECT_EQ(back.depth, im.depth);
  EXPECT_EQ(back.id, im.id);
}

// Every compression render offers reads back what was written, bit for bit, but DWAA,
// which is lossy on R, G, B and on channels named *.Y (N.Y, P.Y, Vector.Y: OpenEXR
// takes Y for luminance), and exact on the rest.
TEST(Exr, EveryLosslessCompressionRoundTripsExactly) {
  FrameImage im = make_frame();
  for (float& v : im.rgba) v = half_of(v);  // what a half channel can hold
  for (float& v : im.normal) v = half_of(v);
  for (const char* name : {"zip", "zips", "piz", "rle", "none", "dwaa"}) {
    ExrCompression compression;
    ASSERT_TRUE(parse_exr_compression(name, compression)) << name;
    EXPECT_STREQ(exr_compression_name(compression), name);
    Result<std::vector<std::uint8_t>> bytes = encode_exr(im, compression);
    ASSERT_TRUE(bytes.ok()) << name;
    Result<FrameImage> back = decode_exr(*bytes, name);
    ASSERT_TRUE(back.ok()) << name;
    EXPECT_EQ(back->depth, im.depth) << name;
    EXPECT_EQ(back->id, im.id) << name;
    for (std::size_t i = 3; i < im.rgba.size(); i += 4) EXPECT_EQ(back->rgba[i], im.rgba[i]) << name << ": alpha";
    for (std::size_t i = 0; i < im.normal.size(); i += 3) {
      for (std::size_t c : {0u, 2u}) {
        EXPECT_EQ(back->normal[i + c], im.normal[i + c]) << name << ": N." << "XYZ"[c];
        EXPECT_EQ(back->position[i + c], im.position[i + c]) << name << ": P." << "XYZ"[c];
      }
    }
    for (std::size_t i = 0; i < im.motion.size(); i += 4)
      for (std::size_t c : {0u, 2u, 3u}) EXPECT_EQ(back->motion[i + c], im.motion[i + c]) << name << ": Vector." << "XYZW"[c];
    if (std::string(name) == "dwaa") continue;
    EXPECT_EQ(back->rgba, im.rgba) << name;
    EXPECT_EQ(back->normal, im.normal) << name;
    EXPECT_EQ(back->position, im.position) << name;
    EXPECT_EQ(back->motion, im.motion) << name;
  }
  ExrCompression unused;
  EXPECT_FALSE(parse_exr_compression("lzma", unused));
  EXPECT_FALSE(parse_exr_compression("ZIP", unused));
}

// A frame large enough for deflate to shrink its blocks (the 3x2 one's are stored as
// they are): smooth ramps, an odd width, and a last ZIP block of 5 lines.
FrameImage make_large_frame() {
  FrameImage im;
  im.width = 67;
  im.height = 37;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const float u = float(x) / 66, v = float(y) / 36;
      im.rgba.insert(im.rgba.end(), {half_of(u), half_of(v), half_of(u * v), 1.0f});
      im.depth.push_back(x == y ? kInf : 3 + u + v);
      im.normal.insert(im.normal.end(), {half_of(u - 0.5f), half_of(0.5f), half_of(v - 0.5f)});
      im.position.insert(im.position.end(), {u * 10, v * -3, u * v});
      im.motion.insert(im.motion.end(), {u, -v, 2 * u, 0.5f});
      im.id.push_back(std::uint32_t(1 + x / 9 + 8 * (y / 9)));
    }
  im.frame = 7;
  return im;
}

// Every channel of `back` bit for bit as `im`'s (the writers' lossless invariant).
void expect_same_pixels(const FrameImage& back, const FrameImage& im, const std::string& name) {
  EXPECT_EQ(back.rgba, im.rgba) << name;
  EXPECT_EQ(back.depth, im.depth) << name;
  EXPECT_EQ(back.normal, im.normal) << name;
  EXPECT_EQ(back.position, im.position) << name;
  EXPECT_EQ(back.motion, im.motion) << name;
  EXPECT_EQ(back.id, im.id) << name;
}

TEST(Exr, ZipBlocksAreDeflatedAndReadBackExactlyWithAnyThreadCount) {
  const FrameImage im = make_large_frame();
  const std::size_t raw = std::size_t(im.width) * im.height * (4 * 2 + 4 + 3 * 2 + 3 * 4 + 8 * 4 + 4);
  for (bool one_line : {false, true}) {
    const char* name = one_line ? "zips" : "zip";
    const detail::ExrChannels channels = detail::frame_channels(im);
    const std::vector<std::uint8_t> one = detail::encode_zip_exr(im, channels, one_line, 1);
    EXPECT_EQ(detail::encode_zip_exr(im, channels, one_line, 3), one) << name << ": the same bytes on 3 threads";
    EXPECT_LT(one.size(), raw / 2) << name << ": its blocks were deflated";
    Result<FrameImage> back = decode_exr(one, name);  // OpenEXR's own reader
    ASSERT_TRUE(back.ok()) << name << ": " << (back.ok() ? "" : back.error().message);
    expect_same_pixels(*back, im, name);
    EXPECT_EQ(back->frame, 7);
  }
}

// Background around content, as render's frames have it: lines of background only,
// content at a line's first or last pixel, one odd pixel at either end, a background
// that equals the content in some channels. The ZIP writer predicts the
// copies a line starts and ends with without packing them (exr_zip.cpp's LineParts);
// a wrong byte there would read back as a wrong value. Its lines of background only,
// at 1-line ZIPS blocks, are blocks of one pixel repeated, deflated once for each
// distinct pixel (UniformBlocks): Z alternates between them, so a block handed the
// wrong one's bytes would read back wrong too. Without `odd_pixels`, every pixel
// outside [3, width - 5) x [2, height - 3) is background.
FrameImage make_framed_frame(int width, int height, bool odd_pixels = true) {
  FrameImage im;
  im.width = width;
  im.height = height;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const bool inside = x >= 3 && x < width - 5 && y >= 2 && y < height - 3;
      const bool odd = odd_pixels && ((y == 4 && x == 0) || (y == 5 && x == width - 1) || (y == 6 && x == 1) ||
                                      (y == 7 && x == width - 2) || (y == 8 && (x == 0 || x == width - 1)));
      if (!inside && !odd) {
        im.rgba.insert(im.rgba.end(), {0.25f, 0.5f, 0.75f, 1.0f});
        // render's background is 0 and +inf; values whose bytes all differ test more
        im.depth.push_back(y % 2 ? kInf : 1.0f / 3.0f);
        im.normal.insert(im.normal.end(), {0, half_of(0.3f), 0});
        im.position.insert(im.position.end(), {0.1f, -2.5f, 1.0f / 3.0f});
        im.motion.insert(im.motion.end(), {0, 1.7f, -1e-3f, 0});
        im.id.push_back(0x01020304u);
        continue;
      }
      const float u = float(x) / float(width), v = float(y) / float(height);
      im.rgba.insert(im.rgba.end(), {half_of(u), 0.5f, half_of(v), 1.0f});  // G and A as the background's
      im.depth.push_back(2 + u * v);
      im.normal.insert(im.normal.end(), {half_of(u), half_of(-v), 0});
      im.position.insert(im.position.end(), {u, v, 1.0f / 3.0f});
      im.motion.insert(im.motion.end(), {u * 7, 0, -v, 0.125f});
      im.id.push_back(std::uint32_t(1 + x % 3));
    }
  return im;
}

TEST(Exr, ZipRunsOfBackgroundReadBackExactly) {
  for (const auto& [width, height] : {std::pair{67, 37}, std::pair{1, 20}, std::pair{9, 17}}) {
    const FrameImage im = make_framed_frame(width, height);
    for (bool one_line : {false, true}) {
      const std::string name = std::string(one_line ? "zips " : "zip ") + std::to_string(width) + "x" +
                               std::to_string(height);
      const detail::ExrChannels channels = detail::frame_channels(im);
      const std::vector<std::uint8_t> bytes = detail::encode_zip_exr(im, channels, one_line, 1);
      EXPECT_EQ(detail::encode_zip_exr(im, channels, one_line, 3), bytes) << name;
      Result<FrameImage> back = decode_exr(bytes, name);
      ASSERT_TRUE(back.ok()) << name << ": " << (back.ok() ? "" : back.error().message);
      expect_same_pixels(*back, im, name);
    }
  }
}

// Where FrameImage::background says the pixels are background, the ZIP writer takes
// them as runs without comparing them: the bytes must be those it makes comparing
// every pixel, with content on the rectangle's first and last columns and rows. A
// rectangle one column too narrow must change them (so the hint is used at all).
TEST(Exr, ZipBytesAreTheSameWhereTheBackgroundIsKnown) {
  for (const auto& [width, height] : {std::pair{67, 37}, std::pair{9, 40}}) {
    FrameImage im = make_framed_frame(width, height, false);
    const detail::ExrChannels channels = detail::frame_channels(im);
    for (bool one_line : {false, true}) {
      const std::string name = std::string(one_line ? "zips " : "zip ") + std::to_string(width) + "x" +
                               std::to_string(height);
      im.background = {};
      const std::vector<std::uint8_t> compared = detail::encode_zip_exr(im, channels, one_line, 1);
      im.background = {true, 3, 2, width - 5, height - 3, {0.25f, 0.5f, 0.75f, 1.0f}};
      EXPECT_EQ(detail::encode_zip_exr(im, channels, one_line, 2), compared) << name;
      im.background.x1 -= 1;
      EXPECT_NE(detail::encode_zip_exr(im, channels, one_line, 1), compared) << name << ": the hint unused";
    }
  }
}

// isal_deflate_stateless_init leaves a field of the stream (hist_bits, the window) as
// it was, and the ZIP writer once deflated with whatever its stack held there: frames
// came out different after a PNG preview had run on the same thread (the sanitizer
// build's Slurm and examples tests found it). Encoded on this thread over a stack
// painted first with one pattern, then another, the bytes must be the same.
[[gnu::noinline]] void paint_stack(std::uint16_t value) {
  [[maybe_unused]] volatile std::uint16_t junk[128 * 1024];
  for (std::size_t i = 0; i < 128 * 1024; ++i) junk[i] = value;
}

TEST(Exr, ZipBytesDoNotDependOnWhatTheStackHeld) {
  const FrameImage im = make_large_frame();
  const detail::ExrChannels channels = detail::frame_channels(im);
  paint_stack(0x00);
  const std::vector<std::uint8_t> clean = detail::encode_zip_exr(im, channels, false, 1);
  paint_stack(9);  // a 512-byte window, had the writer left it to the stack
  EXPECT_EQ(detail::encode_zip_exr(im, channels, false, 1), clean);
}

TEST(Exr, SameFrameGivesSameBytes) {
  auto a = encode_exr(make_frame()), b = encode_exr(make_frame());
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(*a, *b);
  FrameImage other = make_frame();
  other.frame = 43;
  EXPECT_NE(*encode_exr(other), *a);
}

// The matrices are stored transposed (Imath's row-vector convention): a translation
// sits in the last row of the file's matrix, where exrheader shows it.
TEST(Exr, ExrheaderListsChannelsAndAttributes) {
  if (std::system("command -v exrheader > /dev/null 2>&1") != 0) GTEST_SKIP() << "no exrheader";
  const std::string dir = test_output_dir("exr_exrheader");
  ASSERT_TRUE(write_exr(make_frame(), dir + "/f.exr").ok());
  const std::string cmd = "exrheader " + dir + "/f.exr > " + dir + "/header.txt 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const auto bytes = test::parts::read_file(dir + "/header.txt");
  const std::string text(bytes.begin(), bytes.end());
  for (const char* s : {"A, 16-bit floating-point", "B, 16-bit floating-point", "N.X, 16-bit floating-point",
                        "P.X, 32-bit floating-point", "P.Z, 32-bit floating-point",
                        "Vector.X, 32-bit floating-point", "Vector.W, 32-bit floating-point",
                        "forward.u, 32-bit floating-point", "backward.v, 32-bit floating-point", "Z, 32-bit floating-point", "id, 32-bit unsigned integer", "zip, multi-scanline",
                        "frame (type int): 42", "software (type string): \"shardkit render 0.1.0\"",
                        "worldToCamera (type m44f)", "worldToNDC (type m44f)", "    0.5 2 -3 1)"}) {
    EXPECT_NE(text.find(s), std::string::npos) << s << "\n" << text;
  }
}

// Nuke's layers beside Blender's Vector pass: forward = Vector.Z, W (to the next
// frame), backward = -Vector.X, -Y (toward the previous one). Read with OpenEXR
// itself, since read_exr takes the Vector channels only.
TEST(Exr, NukeForwardAndBackwardChannelsMirrorTheVectorPass) {
  const FrameImage im = make_frame();
  Result<std::vector<std::uint8_t>> bytes = encode_exr(im);
  ASSERT_TRUE(bytes.ok());
  Imf::StdISStream in;
  in.str(std::string(bytes->begin(), bytes->end()));
  Imf::InputFile file(in);
  const std::size_t n = 6;
  std::vector<float> planes(4 * n);
  Imf::FrameBuffer fb;
  const char* names[4] = {"forward.u", "forward.v", "backward.u", "backward.v"};
  for (int c = 0; c < 4; ++c)
    fb.insert(names[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(planes.data() + c * n), sizeof(float),
                                   sizeof(float) * 3));
  file.setFrameBuffer(fb);
  file.readPixels(0, 1);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(planes[i], im.motion[i * 4 + 2]) << i;
    EXPECT_EQ(planes[n + i], im.motion[i * 4 + 3]) << i;
    EXPECT_EQ(planes[2 * n + i], -im.motion[i * 4]) << i;
    EXPECT_EQ(planes[3 * n + i], -im.motion[i * 4 + 1]) << i;
  }
}

TEST(Exr, BadFramesAreInternalErrors) {
  const std::string dir = test_output_dir("exr_bad_frames");
  FrameImage im = make_frame();
  im.depth.pop_back();
  Status s = write_exr(im, dir + "/bad.exr");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().kind, ErrorKind::Internal);
  EXPECT_EQ(s.error().message.rfind(dir + "/bad.exr: ", 0), 0u) << s.error().message;
  FrameImage empty;
  empty.width = empty.height = 2;
  EXPECT_FALSE(write_exr(empty, dir + "/empty.exr").ok());
  EXPECT_FALSE(fs::exists(dir + "/bad.exr"));
  EXPECT_FALSE(fs::exists(dir + "/empty.exr"));
}

TEST(Exr, FailedWriteLeavesNoFileAndKeepsTheOldOne) {
  const std::string dir = test_output_dir("exr_atomic");
  EXPECT_FALSE(write_exr(make_frame(), dir + "/missing/f.exr").ok());
  test::parts::write_file(dir + "/f.exr", "old");
  FrameImage bad = make_frame();
  bad.id.resize(2);
  EXPECT_FALSE(write_exr(bad, dir + "/f.exr").ok());
  EXPECT_EQ(test::parts::read_file(dir + "/f.exr").size(), 3u);
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1);  // no temporary left behind
}

TEST(Exr, ReadErrorsAreOneLineInputErrors) {
  const std::string dir = test_output_dir("exr_read_errors");
  test::parts::write_file(dir + "/junk.exr", "this is not an EXR file at all");
  for (const std::string& path : {dir + "/junk.exr", dir + "/absent.exr"}) {
    Result<FrameImage> r = read_exr(path);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().kind, ErrorKind::Input);
    EXPECT_EQ(r.error().message.rfind(path + ": ", 0), 0u) << r.error().message;
    EXPECT_EQ(r.error().message.find('\n'), std::string::npos) << r.error().message;
  }
  // A truncated file: OpenEXR throws part-way through.
  auto bytes = *encode_exr(make_frame());
  bytes.resize(bytes.size() - 20);
  Result<FrameImage> cut = decode_exr(bytes, "cut.exr");
  ASSERT_FALSE(cut.ok());
  EXPECT_EQ(cut.error().message.rfind("cut.exr: ", 0), 0u);
}

// ---------------------------------------------------------------------------------------
// PNG previews and decode_image.

TEST(PngPreview, SrgbTransferFunction) {
  EXPECT_EQ(linear_to_srgb8(0), 0);
  EXPECT_EQ(linear_to_srgb8(1), 255);
  EXPECT_EQ(linear_to_srgb8(2), 255);
  EXPECT_EQ(linear_to_srgb8(-1), 0);
  EXPECT_EQ(linear_to_srgb8(std::nan("")), 0);
  EXPECT_EQ(linear_to_srgb8(0.0031308 / 2), 5);       // linear segment: 12.92 * v * 255 = 5.16
  EXPECT_EQ(linear_to_srgb8(0.18), 118);              // mid grey: 0.4614 * 255 = 117.66
  EXPECT_EQ(linear_to_srgb8(0.5), 188);               // 0.7354 * 255 = 187.52
  EXPECT_EQ(linear_to_srgb8(0.001), 3);               // 12.92e-3 * 255 = 3.29
}

TEST(PngPreview, StraightAlphaSrgbDecodesBack) {
  FrameImage im;
  im.width = 2;
  im.height = 2;
  // Premultiplied: (0.09, 0.09, 0.09, 0.5) is 0.18 grey at half coverage.
  im.rgba = {1, 0, 0, 1, 0.09f, 0.09f, 0.09f, 0.5f, 0.3f, 0.3f, 0.3f, 0, 2, 0.5f, -1, 1};
  const std::string path = test_output_dir("png_preview") + "/p.png";
  ASSERT_TRUE(write_png_preview(im, path).ok());
  Image png{"preview", "image/png", test::parts::read_file(path)};
  Result<DecodedImage> d = decode_image(png);
  ASSERT_TRUE(d.ok()) << d.error().message;
  ASSERT_EQ(d->width, 2);
  ASSERT_EQ(d->height, 2);
  const std::vector<std::uint8_t> expected = {255, 0, 0, 255, 118, 118, 118, 128,
                                              0,   0, 0, 0,   255, 188, 0,   255};
  EXPECT_EQ(d->rgba, expected);
  EXPECT_EQ(*encode_png_preview(im), png.bytes);  // deterministic
}

// The preview converts through a table of the doubles where linear_to_srgb8 steps up
// (table_srgb8), not the function. At each step, the least double that reaches it and
// the one below must convert as the function converts them.
TEST(PngPreview, TheTableStepsWhereTheTransferFunctionDoes) {
  for (int k = 1; k < 256; ++k) {
    std::uint64_t lo = 0, hi = std::bit_cast<std::uint64_t>(1.0);  // the test's own bisection
    while (hi - lo > 1) {
      const std::uint64_t mid = lo + (hi - lo) / 2;
      (linear_to_srgb8(std::bit_cast<double>(mid)) >= k ? hi : lo) = mid;
    }
    for (std::uint64_t bits : {lo, hi, hi + 1}) {
      const double v = std::bit_cast<double>(bits);
      ASSERT_EQ(table_srgb8(v), linear_to_srgb8(v)) << "step " << k << ", linear " << v;
    }
  }
  for (double v : {-1.0, 0.0, 1.0, 2.0, std::nan(""), 1e-300}) EXPECT_EQ(table_srgb8(v), linear_to_srgb8(v)) << v;
}

// Every pixel of a sweep through [0, 1], each step's value and its neighbours a float
// apart among them, comes back from the PNG as the function gives it; the PNG's
// deflate (ISA-L's) decodes with another library's inflate (stb's).
TEST(PngPreview, EveryValueAsTheTransferFunctionGivesIt) {
  std::vector<float> values;
  for (int i = 0; i <= 4096; ++i) values.push_back(float(i) / 4096);
  for (int k = 1; k < 256; ++k) {  // near each of the function's 255 steps, found by bisection
    float lo = 0, hi = 1;
    for (int it = 0; it < 40; ++it) (linear_to_srgb8((lo + hi) / 2) >= k ? hi : lo) = (lo + hi) / 2;
    for (float v : {std::nextafter(hi, 0.0f), hi, std::nextafter(hi, 2.0f)}) values.push_back(v);
  }
  FrameImage im;
  im.width = int(values.size());
  im.height = 1;
  for (float v : values) im.rgba.insert(im.rgba.end(), {v, v, v, 1.0f});
  Result<std::vector<std::uint8_t>> png = encode_png_preview(im);
  ASSERT_TRUE(png.ok());
  Result<DecodedImage> d = decode_image(Image{"sweep", "image/png", *png});
  ASSERT_TRUE(d.ok()) << d.error().message;
  ASSERT_EQ(d->rgba.size(), values.size() * 4);
  for (std::size_t i = 0; i < values.size(); ++i)
    ASSERT_EQ(d->rgba[4 * i], linear_to_srgb8(values[i])) << "linear " << values[i];
}

TEST(PngPreview, NeedsColour) {
  FrameImage im = make_frame();
  im.rgba.clear();
  Status s = write_png_preview(im, test_output_dir("png_no_colour") + "/p.png");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("p.png: "), std::string::npos);
}

TEST(DecodeImage, FixturePng) {
  Image image{"stone_albedo", "image/png", test::parts::kPng1x1};
  Result<DecodedImage> d = decode_image(image);
  ASSERT_TRUE(d.ok()) << d.error().message;
  EXPECT_EQ(d->width, 1);
  EXPECT_EQ(d->height, 1);
  // The PNG's one scanline is filter 0, then R, G, B = 192, 128, 64; no alpha: opaque.
  EXPECT_EQ(d->rgba, (std::vector<std::uint8_t>{192, 128, 64, 255}));
}

TEST(DecodeImage, GarbageIsAnInputErrorNamingTheImage) {
  Image image{"broken", "image/png", {1, 2, 3, 4, 5}};
  Result<DecodedImage> d = decode_image(image);
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.error().kind, ErrorKind::Input);
  EXPECT_EQ(d.error().message.rfind("image 'broken': cannot decode", 0), 0u) << d.error().message;
  EXPECT_FALSE(decode_image(Image{"none", "image/png", {}}).ok());
}

}  // namespace
}  // namespace shardkit::io
