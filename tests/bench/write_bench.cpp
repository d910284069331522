// Benchmark: encoding a parts scene as GLB, the last phase of every fracture run.
// Usage: write_bench PARTS.glb [--runs N] [--write OUT.glb]
// Reads the parts file once, then prints the median of N encodes into one buffer
// (MB/s of output) and, with --write, of N writes of the file as fracture writes it
// (write_parts_scene: encoded in pieces and written with writev, no joined copy).
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "shardkit/io/read_parts.h"
#include "shardkit/io/write_gltf.h"
#include "shardkit/timer.h"
#include "tool.h"

int main(int argc, char** argv) {
  // The allocator settings the tools run with (cli/common/tool.cpp).
  shardkit::cli::detail::keep_freed_memory();
  using namespace shardkit;
  std::string path, out;
  int runs = 7;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--runs" && i + 1 < argc) runs = std::stoi(argv[++i]);
    else if (a == "--write" && i + 1 < argc) out = argv[++i];
    else path = a;
  }
  Result<PartsScene> scene = io::read_parts_scene(path);
  if (!scene) {
    std::fprintf(stderr, "write_bench: %s\n", scene.error().message.c_str());
    return 2;
  }
  std::vector<double> ms;
  std::size_t bytes = 0;
  for (int r = 0; r < runs; ++r) {
    const SteadyTime start = now();
    Result<std::vector<std::uint8_t>> glb = io::encode_parts_scene(*scene, io::GltfContainer::Glb);
    ms.push_back(ms_since(start));
    if (!glb) {
      std::fprintf(stderr, "write_bench: %s\n", glb.error().message.c_str());
      return 1;
    }
    bytes = glb->size();
  }
  std::sort(ms.begin(), ms.end());
  const double median = ms[ms.size() / 2];
  std::printf("%s: %zu parts -> %.1f MB of GLB, median of %d encodes %.1f ms (%.0f MB/s)\n", path.c_str(),
              scene->parts.size(), bytes / 1e6, runs, median, bytes / 1e3 / median);
  if (out.empty()) return 0;
  ms.clear();
  for (int r = 0; r < runs; ++r) {
    const SteadyTime start = now();
    if (Status s = io::write_parts_scene(*scene, out); !s) {
      std::fprintf(stderr, "write_bench: %s\n", s.error().message.c_str());
      return 1;
    }
    ms.push_back(ms_since(start));
  }
  std::sort(ms.begin(), ms.end());
  std::printf("%s: median of %d writes %.1f ms (%.0f MB/s)\n", out.c_str(), runs, ms[ms.size() / 2],
              bytes / 1e3 / ms[ms.size() / 2]);
  return 0;
}
