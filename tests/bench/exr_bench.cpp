// Benchmark: render's EXR encode alone. Decodes FILE.exr once (any frame render wrote,
// e.g. render_bench --write DIR --aov every leaves DIR/render_bench_torus.exr), then
// encodes it N times with the compression given and prints the median and the fastest
// time and the file's size. Build it at two commits to compare two writers on the
// same frame (docs/performance.md). It times the frame twice, in turn: as a decoded
// file (every pixel compared to find the background's runs) and as render hands it
// over, FrameImage::background marking the pixels outside the 16-pixel tiles that
// hold anything else than the top-left pixel (what render's renderer draws in).
// Usage: exr_bench FILE.exr [--runs N] [--threads N] [--compression zip|zips|piz|rle|none|dwaa]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <cstring>

#include "shardkit/io/exr.h"
#include "shardkit/timer.h"

namespace {

using namespace shardkit;

// Whether pixel i equals pixel 0 in every array, bit for bit.
bool like_first(const FrameImage& im, std::size_t i) {
  bool same = im.id.empty() || im.id[i] == im.id[0];
  for (const FloatChannelGroup& g : kFloatChannelGroups) {
    const std::vector<float>& a = im.*g.array;
    const std::size_t k = std::size_t(g.components);
    if (!a.empty()) same = same && std::memcmp(&a[i * k], &a[0], k * sizeof(float)) == 0;
  }
  return same;
}

// The tiles render's renderer would have drawn in, as FrameImage::background.
BackgroundOutside drawn_tiles(const FrameImage& im) {
  constexpr int kTile = 16;
  int x0 = im.width, y0 = im.height, x1 = 0, y1 = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      if (!like_first(im, std::size_t(y) * std::size_t(im.width) + std::size_t(x)))
        x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x + 1), y1 = std::max(y1, y + 1);
  if (x0 >= x1) return {true, 0, 0, 0, 0, {im.rgba[0], im.rgba[1], im.rgba[2], im.rgba[3]}};
  const auto up = [&](int v, int limit) { return std::min(limit, (v + kTile - 1) / kTile * kTile); };
  return {true, x0 / kTile * kTile, y0 / kTile * kTile, up(x1, im.width), up(y1, im.height),
          {im.rgba[0], im.rgba[1], im.rgba[2], im.rgba[3]}};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return std::fprintf(stderr, "usage: exr_bench FILE.exr [--runs N] [--threads N] [--compression NAME]\n"), 2;
  int runs = 15;
  unsigned threads = 0;
  io::ExrCompression compression = io::ExrCompression::Zip;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--runs" && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
    else if (a == "--threads" && i + 1 < argc) threads = unsigned(std::max(0, std::atoi(argv[++i])));
    else if (a == "--compression" && i + 1 < argc && io::parse_exr_compression(argv[i + 1], compression)) ++i;
    else return std::fprintf(stderr, "exr_bench: bad argument %s\n", a.c_str()), 2;
  }
  io::set_exr_threads(threads);
  Result<FrameImage> frame = io::read_exr(argv[1]);
  if (!frame) return std::fprintf(stderr, "exr_bench: %s\n", frame.error().message.c_str()), 2;
  if (frame->rgba.empty()) return std::fprintf(stderr, "exr_bench: %s has no colour\n", argv[1]), 2;
  FrameImage rendered = *frame;
  rendered.background = drawn_tiles(rendered);
  std::vector<double> ms[2];
  std::vector<std::uint8_t> bytes[2];
  for (int r = 0; r < runs + 1; ++r)  // the first encode warms the thread pool and the pages up
    for (int k = 0; k < 2; ++k) {
      const SteadyTime start = now();
      const Result<std::vector<std::uint8_t>> encoded = io::encode_exr(k == 0 ? *frame : rendered, compression);
      if (!encoded) return std::fprintf(stderr, "exr_bench: %s\n", encoded.error().message.c_str()), 1;
      if (r > 0) ms[k].push_back(ms_since(start));
      bytes[k] = encoded.value();
    }
  for (int k = 0; k < 2; ++k) {
    std::sort(ms[k].begin(), ms[k].end());
    std::printf("%s: %dx%d, %s, %s: encode median of %d %.1f ms, fastest %.1f ms, %zu bytes\n", argv[1],
                frame->width, frame->height, io::exr_compression_name(compression),
                k == 0 ? "as decoded" : "as rendered", runs, ms[k][ms[k].size() / 2], ms[k].front(), bytes[k].size());
  }
  if (bytes[0] != bytes[1]) return std::fprintf(stderr, "exr_bench: the two encodes differ\n"), 1;
  return 0;
}
