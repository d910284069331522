// Benchmark: one plane through a large closed mesh, both halves capped, or Voronoi
// cells from a points file or N random seeds.
// Usage: fracture_bench [MESH] [--plane A,B,C,D | --points FILE | --voronoi N] [--runs N] [--threads T]
// Without MESH it builds a 262,144-triangle torus. Prints the median of N runs of
// the whole library call (weld, cut, cap, components, mass properties) and its phases,
// after the mesh (and points file) are read.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "bench_shapes.h"
#include "shardkit/fracture/fracture.h"
#include "shardkit/io/read_model.h"
#include "shardkit/io/read_points.h"
#include "shardkit/parallel.h"
#include "shardkit/timer.h"
#include "tool.h"

namespace {

using namespace shardkit;

}  // namespace

int main(int argc, char** argv) {
  // The allocator settings the tools run with (cli/common/tool.cpp).
  shardkit::cli::detail::keep_freed_memory();
  std::string path;
  fracture::Plane plane{0.05, 0.02, 1, -0.013};
  int runs = 7;
  unsigned threads = 0;
  std::string points;
  std::size_t voronoi = 0;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--runs" && i + 1 < argc) runs = std::stoi(argv[++i]);
    else if (a == "--points" && i + 1 < argc) points = argv[++i];
    else if (a == "--voronoi" && i + 1 < argc) voronoi = std::stoul(argv[++i]);
    else if (a == "--threads" && i + 1 < argc) threads = static_cast<unsigned>(std::stoul(argv[++i]));
    else if (a == "--plane" && i + 1 < argc)
      std::sscanf(argv[++i], "%lf,%lf,%lf,%lf", &plane.a, &plane.b, &plane.c, &plane.d);
    else path = a;
  }
  Model model;
  if (path.empty()) {
    model = bench_shapes::torus(512, 256);
  } else {
    Result<Model> read = io::read_model(path);
    if (!read) {
      std::fprintf(stderr, "fracture_bench: %s\n", read.error().message.c_str());
      return 2;
    }
    model = std::move(*read);
  }
  fracture::FractureSettings settings;
  std::string pattern = "1 plane";
  if (!points.empty()) {
    Result<std::vector<std::uint8_t>> bytes = io::read_file_bytes(points);
    Result<std::vector<Vec3>> seeds = bytes ? io::read_seed_points(*bytes, points) : Result<std::vector<Vec3>>(bytes.error());
    if (!seeds) {
      std::fprintf(stderr, "fracture_bench: %s\n", seeds.error().message.c_str());
      return 2;
    }
    settings.seed_points = std::move(*seeds);
    pattern = std::to_string(settings.seed_points.size()) + " seed points";
  } else if (voronoi > 0) {
    settings.voronoi_count = voronoi;
    pattern = std::to_string(voronoi) + " random seeds";
  } else {
    settings.planes = {plane};
  }
  settings.threads = threads;  // 0: every hardware thread
  std::vector<double> totals;
  std::map<std::string, std::vector<double>> phases;
  std::size_t parts = 0, open_parts = 0;
  double volume_error = 0;
  for (int r = 0; r < runs; ++r) {
    const SteadyTime start = now();
    Result<fracture::FractureOutput> out = fracture::fracture_model(model, settings);
    totals.push_back(ms_since(start));
    if (!out) {
      std::fprintf(stderr, "fracture_bench: %s\n", out.error().message.c_str());
      return 1;
    }
    parts = out->scene.parts.size();
    open_parts = 0;
    for (const Part& p : out->scene.parts) open_parts += !p.closed;
    volume_error = out->volume_error;
    for (const auto& [name, ms] : out->timings_ms) phases[name].push_back(ms);
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  std::printf("mesh %s: %zu triangles, %s -> %zu parts (%zu not closed), volume error %.2e, %u threads\n",
              path.empty() ? "torus(512x256)" : path.c_str(), model.mesh.triangles.size(), pattern.c_str(), parts,
              open_parts, volume_error, threads == 0 ? hardware_threads() : threads);
  std::printf("fracture_model median of %d runs: %.1f ms\n", runs, median(totals));
  for (const auto& [name, v] : phases) std::printf("  %-10s %8.1f ms\n", name.c_str(), median(v));
  return 0;
}
