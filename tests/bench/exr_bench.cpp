// Benchmark: render's EXR encode alone. Decodes FILE.exr once (any frame render wrote,
// e.g. render_bench --write DIR --aov every leaves DIR/render_bench_torus.exr), then
// encodes it N times with the compression given and prints the median and the fastest
// time and the file's size. Build it at two commits to compare two writers on the
// same frame (docs/performance.md).
// Usage: exr_bench FILE.exr [--runs N] [--threads N] [--compression zip|zips|piz|rle|none|dwaa]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "shardkit/io/exr.h"
#include "shardkit/timer.h"

int main(int argc, char** argv) {
  using namespace shardkit;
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
  std::vector<double> ms;
  std::size_t bytes = 0;
  for (int r = 0; r < runs + 1; ++r) {  // the first encode warms the thread pool and the pages up
    const SteadyTime start = now();
    const Result<std::vector<std::uint8_t>> encoded = io::encode_exr(*frame, compression);
    if (!encoded) return std::fprintf(stderr, "exr_bench: %s\n", encoded.error().message.c_str()), 1;
    if (r > 0) ms.push_back(ms_since(start));
    bytes = encoded->size();
  }
  std::sort(ms.begin(), ms.end());
  std::printf("%s: %dx%d, %s, encode median of %d %.1f ms, fastest %.1f ms, %zu bytes\n", argv[1], frame->width,
              frame->height, io::exr_compression_name(compression), runs, ms[ms.size() / 2], ms.front(), bytes);
  return 0;
}
