// Benchmark: one plane through a large closed mesh, both halves capped.
// Usage: fracture_bench [MESH] [--plane A,B,C,D] [--runs N]
// Without MESH it builds a 262,144-triangle torus. Prints the median of N runs of
// the whole library call (weld, cut, cap, components, mass properties) and its phases.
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
#include "shardkit/timer.h"

namespace {

using namespace shardkit;

}  // namespace

int main(int argc, char** argv) {
  std::string path;
  fracture::Plane plane{0.05, 0.02, 1, -0.013};
  int runs = 7;
  unsigned threads = 0;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--runs" && i + 1 < argc) runs = std::stoi(argv[++i]);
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
  settings.planes = {plane};
  settings.threads = threads;  // 0: every hardware thread
  std::vector<double> totals;
  std::map<std::string, std::vector<double>> phases;
  std::size_t parts = 0;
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
    volume_error = out->volume_error;
    for (const auto& [name, ms] : out->timings_ms) phases[name].push_back(ms);
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  std::printf("mesh %s: %zu triangles, 1 plane -> %zu parts, volume error %.2e\n",
              path.empty() ? "torus(512x256)" : path.c_str(), model.mesh.triangles.size(), parts, volume_error);
  std::printf("fracture_model median of %d runs: %.1f ms\n", runs, median(totals));
  for (const auto& [name, v] : phases) std::printf("  %-10s %8.1f ms\n", name.c_str(), median(v));
  return 0;
}
