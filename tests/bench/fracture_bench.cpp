// Benchmark: one plane through a large closed mesh, both halves capped.
// Usage: fracture_bench [MESH] [--plane A,B,C,D] [--runs N]
// Without MESH it builds a 262,144-triangle torus. Prints the median of N runs of
// the whole library call (weld, cut, cap, components, mass properties) and its phases.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "shardkit/fracture/fracture.h"
#include "shardkit/io/read_model.h"

namespace {

using namespace shardkit;

Model torus(int nu, int nv) {
  Model m;
  m.name = "torus";
  m.materials.push_back(Material{.name = "surface"});
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      double u = 2 * std::numbers::pi * i / nu, v = 2 * std::numbers::pi * j / nv;
      double r = 1.0 + 0.35 * std::cos(v);
      m.mesh.positions.push_back({r * std::cos(u), r * std::sin(u), 0.35 * std::sin(v)});
    }
  auto at = [&](int i, int j) { return static_cast<std::uint32_t>((i % nu) * nv + (j % nv)); };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      m.mesh.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.mesh.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  m.mesh.triangle_material.assign(m.mesh.triangles.size(), 0);
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  std::string path;
  fracture::Plane plane{0.05, 0.02, 1, -0.013};
  int runs = 7;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--runs" && i + 1 < argc) runs = std::stoi(argv[++i]);
    else if (a == "--plane" && i + 1 < argc)
      std::sscanf(argv[++i], "%lf,%lf,%lf,%lf", &plane.a, &plane.b, &plane.c, &plane.d);
    else path = a;
  }
  Model model;
  if (path.empty()) {
    model = torus(512, 256);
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
  std::vector<double> totals;
  std::map<std::string, std::vector<double>> phases;
  std::size_t parts = 0;
  double volume_error = 0;
  for (int r = 0; r < runs; ++r) {
    auto start = std::chrono::steady_clock::now();
    Result<fracture::FractureOutput> out = fracture::fracture_model(model, settings);
    totals.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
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
