// Benchmark: one frame of render's GL renderer at 1920x1080 (4x MSAA unless --samples), on two scenes:
//   torus    a 228,480-triangle torus cut by one plane: two closed halves, 236,288
//            triangles with the caps;
//   shards   a sphere cut by 15 planes into 201 parts (18,780 triangles).
// Usage: render_bench [--runs N] [--size WxH] [--samples N] [--device software|gpu]
//                     [--aov rgba,z|every] [--shading auto|deferred|forward] [--write DIR]
//                     [--scene torus|shards]   (one of them; both by default)
//                     [--shadow-tolerance TEXELS]  (RenderSettings::shadow_tolerance_texels; 0 = exact)
// Prints, per scene, the median of N frames of Renderer::render (draw, MSAA resolve,
// read back of render's default AOVs; of colour and depth only with --aov rgba,z, as
// pyrender reads; of every AOV, P and vectors too, with --aov every), of render + EXR
// encode and atomic write one after the other, and the mean cost of a frame when its
// EXR is written while the next renders, as render's jobs do (and the process's CPU
// time a frame there). --write DIR
// also writes each scene as DIR/NAME.glb and its camera as DIR/NAME.camera (eye,
// target, up, yfov, znear, zfar, one line) for the pyrender peer (pyrender_frame.py).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <numbers>
#include <string>
#include <vector>

#include "bench_shapes.h"
#include "shardkit/fracture/fracture.h"
#include "shardkit/io/exr.h"

#include <future>
#include "shardkit/io/write_gltf.h"
#include "shardkit/render/camera.h"
#include "shardkit/render/renderer.h"
#include "shardkit/timer.h"

namespace {

using namespace shardkit;

Model sphere(int stacks, int slices) {
  Model m;
  m.name = "sphere";
  m.materials.push_back(Material{.name = "surface", .base_color = {0.6, 0.65, 0.7, 1}});
  m.mesh.positions.push_back({0, 0, 1});
  for (int i = 1; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      double t = std::numbers::pi * i / stacks, p = 2 * std::numbers::pi * j / slices;
      m.mesh.positions.push_back({std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t)});
    }
  m.mesh.positions.push_back({0, 0, -1});
  const auto ring = [&](int i, int j) { return std::uint32_t(1 + (i - 1) * slices + (j % slices)); };
  const std::uint32_t bottom = std::uint32_t(m.mesh.positions.size() - 1);
  for (int j = 0; j < slices; ++j) {
    m.mesh.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
    for (int i = 1; i + 1 < stacks; ++i) {
      m.mesh.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      m.mesh.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
    m.mesh.triangles.push_back({ring(stacks - 1, j), bottom, ring(stacks - 1, j + 1)});
  }
  m.mesh.triangle_material.assign(m.mesh.triangles.size(), 0);
  return m;
}

// Five slightly tilted planes per axis: a 6 x 6 x 6 lattice of cells, of which the
// ones inside the unit sphere become parts.
std::vector<fracture::Plane> lattice_planes() {
  std::vector<fracture::Plane> planes;
  for (int axis = 0; axis < 3; ++axis)
    for (int k = -2; k <= 2; ++k) {
      double n[3] = {0.03 * (axis + 1), 0.02 * (k + 3), 0.025};
      n[axis] = 1;
      planes.push_back({n[0], n[1], n[2], -0.32 * k - 0.01 * axis});
    }
  return planes;
}

Result<PartsScene> fractured(const Model& model, std::vector<fracture::Plane> planes) {
  fracture::FractureSettings settings;
  settings.planes = std::move(planes);
  Result<fracture::FractureOutput> out = fracture::fracture_model(model, settings);
  if (!out) return out.error();
  return std::move(out->scene);
}

// CPU time of every thread of the process: the work a frame is, on both cores
// (oneTBB's and llvmpipe's waiting spins included).
double process_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) / 1e6;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}


// The AOV sets timed: render's default, pyrender's (colour and depth) and all of them.
enum class Aovs { Default, RgbaZ, Every };

struct Options {
  int runs = 15, width = 1920, height = 1080, samples = 4;
  render::Device device = render::Device::Software;
  render::Shading shading = render::Shading::Automatic;
  std::string write_dir, scene;  // scene: "" for both
  Aovs aovs = Aovs::Default;
  double shadow_tolerance = render::RenderSettings{}.shadow_tolerance_texels;
};

const char* aov_names(Aovs a) {
  return a == Aovs::RgbaZ ? "R,G,B,A,Z" : a == Aovs::Every ? "R,G,B,A,Z,N,P,Vector,id" : "R,G,B,A,Z,N,id";
}

Status write_scene(const PartsScene& scene, const render::Camera& c, const std::string& dir, const std::string& name) {
  if (Status s = io::write_parts_scene(scene, dir + "/" + name + ".glb"); !s) return s;
  FILE* f = std::fopen((dir + "/" + name + ".camera").c_str(), "w");
  if (!f) return internal_error(dir + "/" + name + ".camera: cannot write");
  std::fprintf(f, "%.17g %.17g %.17g  %.17g %.17g %.17g  %.17g %.17g %.17g  %.17g %.17g %.17g\n", c.eye.x, c.eye.y,
               c.eye.z, c.target.x, c.target.y, c.target.z, c.up.x, c.up.y, c.up.z, c.yfov, c.znear, c.zfar);
  std::fclose(f);
  return {};
}

// Times one scene: the renderer is made and loaded once, as render does per job.
Status bench(const std::string& name, PartsScene scene, const Options& o) {
  RenderInput input;
  input.scene = std::move(scene);
  std::size_t triangles = 0;
  for (const Part& p : input.scene.parts) triangles += p.mesh.triangles.size();
  const render::Camera camera = render::auto_camera(input, double(o.width) / o.height, 45 * std::numbers::pi / 180);
  if (!o.write_dir.empty())
    if (Status s = write_scene(input.scene, camera, o.write_dir, name); !s) return s;
  render::RenderSettings settings;
  settings.width = o.width, settings.height = o.height, settings.samples = o.samples, settings.device = o.device;
  settings.shading = o.shading;
  settings.shadow_tolerance_texels = o.shadow_tolerance;
  settings.normal = settings.id = o.aovs != Aovs::RgbaZ;
  settings.position = settings.vectors = o.aovs == Aovs::Every;
  Result<std::unique_ptr<render::Renderer>> renderer = render::Renderer::create(settings);
  if (!renderer) return renderer.error();
  if (Status s = (*renderer)->load(input, {}); !s) return s;
  std::vector<double> frame_ms, with_exr_ms;
  const std::string exr = (o.write_dir.empty() ? std::string("/tmp") : o.write_dir) + "/render_bench_" + name + ".exr";
  FrameImage image;  // reused, as render's jobs do
  for (int r = 0; r < o.runs + 1; ++r) {  // the first frame warms caches and shader variants up
    const SteadyTime start = now();
    if (Status s = (*renderer)->render_into(0, camera, image); !s) return s;
    const double frame = ms_since(start);
    if (Status s = io::write_exr(image, exr); !s) return s;
    if (r == 0) continue;
    frame_ms.push_back(frame);
    with_exr_ms.push_back(ms_since(start));
  }
  // As render runs a job: frame N's EXR written on another thread while N + 1 renders.
  // A job's first frame into each of its two images pays for their fresh pages and
  // the full background fill (about 60 ms each for the torus at one sample, one
  // thread): warmed up first, as the frames above are and as pyrender_frame.py's are,
  // so that the mean is what every later frame of a job costs.
  FrameImage images[2];
  for (FrameImage& im : images) {
    if (Status s = (*renderer)->render_into(0, camera, im); !s) return s;
    if (Status s = io::write_exr(im, exr); !s) return s;
  }
  std::future<Status> writing;
  const double cpu_start = process_cpu_ms();
  const SteadyTime start = now();
  for (int r = 0; r < o.runs; ++r) {
    FrameImage& im = images[r % 2];
    if (Status s = (*renderer)->render_into(0, camera, im); !s) return s;
    if (writing.valid())
      if (Status s = writing.get(); !s) return s;
    writing = std::async(std::launch::async, [&im, &exr] { return io::write_exr(im, exr); });
  }
  if (Status s = writing.get(); !s) return s;
  const double overlapped = ms_since(start) / o.runs;
  const double cpu = (process_cpu_ms() - cpu_start) / o.runs;
  const char* shading = (*renderer)->shading() == render::Shading::Forward ? "forward" : "deferred";
  std::printf("%s: %zu parts, %zu triangles, %dx%d, %d samples, %s (%s)\n", name.c_str(), input.scene.parts.size(),
              triangles, o.width, o.height, (*renderer)->samples(), shading, (*renderer)->device_description().c_str());
  std::printf("  render frame (draw, resolve, read back %s) median of %d: %.1f ms\n", aov_names(o.aovs), o.runs,
              median(frame_ms));
  std::printf("  render frame + EXR written, one after the other       median of %d: %.1f ms\n", o.runs,
              median(with_exr_ms));
  std::printf("  a frame with its EXR written while the next renders   mean of %d: %.1f ms\n", o.runs, overlapped);
  std::printf("    the process's CPU time a frame there (all threads)  mean of %d: %.1f ms\n", o.runs, cpu);
  return {};
}

}  // namespace

int main(int argc, char** argv) {
  io::set_exr_threads(0);  // every core, as render sets it
  Options o;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--runs" && i + 1 < argc) o.runs = std::max(1, std::atoi(argv[++i]));
    else if (a == "--size" && i + 1 < argc) std::sscanf(argv[++i], "%dx%d", &o.width, &o.height);
    else if (a == "--samples" && i + 1 < argc) o.samples = std::atoi(argv[++i]);
    else if (a == "--device" && i + 1 < argc) o.device = std::string(argv[++i]) == "gpu" ? render::Device::Gpu : render::Device::Software;
    else if (a == "--write" && i + 1 < argc) o.write_dir = argv[++i];
    else if (a == "--scene" && i + 1 < argc) o.scene = argv[++i];
    else if (a == "--shadow-tolerance" && i + 1 < argc) o.shadow_tolerance = std::atof(argv[++i]);
    else if (a == "--aov" && i + 1 < argc) {
      const std::string v = argv[++i];
      o.aovs = v == "rgba,z" ? Aovs::RgbaZ : v == "every" ? Aovs::Every : Aovs::Default;
    } else if (a == "--shading" && i + 1 < argc) {
      const std::string v = argv[++i];
      o.shading = v == "forward" ? render::Shading::Forward : v == "deferred" ? render::Shading::Deferred
                                                                               : render::Shading::Automatic;
    }
    else return std::fprintf(stderr, "render_bench: unknown argument %s\n", a.c_str()), 2;
  }
  const Material clay{.name = "surface", .base_color = {0.8, 0.7, 0.5, 1}};
  Result<PartsScene> torus_parts = fractured(shardkit::bench_shapes::torus(476, 240, clay), {{0.05, 0.02, 1, -0.013}});
  Result<PartsScene> shards = fractured(sphere(37, 74), lattice_planes());
  for (Result<PartsScene>* s : {&torus_parts, &shards})
    if (!*s) return std::fprintf(stderr, "render_bench: %s\n", s->error().message.c_str()), 1;
  for (auto& [name, scene] : {std::pair{"torus", &torus_parts}, std::pair{"shards", &shards}})
    if (o.scene.empty() || o.scene == name)
      if (Status s = bench(name, std::move(**scene), o); !s)
        return std::fprintf(stderr, "render_bench: %s\n", s.error().message.c_str()), 1;
  return 0;
}
