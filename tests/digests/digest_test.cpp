// Committed digests, as Box2D's determinism test keeps one: each library call runs on
// a procedural input and the content hash of what it produces is compared with a
// digest written here. A compiler flag, a dependency update or a change of code that
// moves a single bit of the output fails this test, not only a difference between
// two runs of one build.
//
// When a change is meant to alter the output, the failure prints the new digest:
// check the output by eye (docs/ says how), then commit the new value with the change.
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "shardkit/render/renderer.h"
#include "shapes.h"
#include "shardkit/fracture/fracture.h"
#include "shardkit/io/content_hash.h"
#include "shardkit/io/write_animation.h"
#include "shardkit/io/write_gltf.h"
#include "shardkit/io/write_track.h"
#include "shardkit/sim/script.h"
#include "shardkit/sim/simulate.h"

namespace shardkit::test {
namespace {

// Our build (GCC 12.2, -ffp-contract=off -fno-tree-slp-vectorize, Debian 12's CGAL,
// tinygltf and nlohmann) and its digests.
constexpr const char* kFractureDigest = "fnv1a64:9b3fe23eb3c9b5d5";
constexpr const char* kSimulateDigest = "fnv1a64:2263c7d8051aa8da";
constexpr const char* kTrackDigest = "fnv1a64:39217daa942570b3";
// llvmpipe's pixels depend on Mesa's version and on the vector width LLVM picks for
// the CPU, so the render digest holds only on the renderer it was taken on.
constexpr const char* kRenderer = "llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile) Mesa 22.3.6";
constexpr const char* kRenderDigest = "fnv1a64:84526a60183c6b43";

std::vector<std::uint8_t> as_bytes(const std::string& text) { return {text.begin(), text.end()}; }

template <class T>
void append(std::vector<std::uint8_t>& out, const std::vector<T>& values) {
  const std::size_t at = out.size();
  out.resize(at + values.size() * sizeof(T));
  if (!values.empty()) std::memcpy(out.data() + at, values.data(), values.size() * sizeof(T));
}

// A torus off the origin, cut by three planes in general position.
const fracture::FractureOutput& torus_parts() {
  static const fracture::FractureOutput out = [] {
    fracture::FractureSettings settings;
    settings.planes = {{0.3, 0.2, 1, 0.45}, {1, -1, 0.1, 1.6}, {0, 1, 0.4, -1.6}};  // through the centre
    settings.density = 2.5;
    Result<fracture::FractureOutput> cut =
        fracture::fracture_model(as_model(transformed(torus_mesh(1, 0.35, 48, 24), 1, {0.5, 2, -1}), "torus"), settings);
    EXPECT_TRUE(cut.ok()) << cut.error().message;
    return cut.ok() ? std::move(*cut) : fracture::FractureOutput{};
  }();
  return out;
}

// The parts thrown by a blast and falling onto a floor, with a smoke group.
constexpr const char* kScript = R"(fps 30
frames 40
substeps 4
seed 11
group pieces
  Gravity (0, -9.81, 0)
  at 0.0
    Explosion center=(0.5, 1.5, -1) radius=0.1 magnitude=40 sigma=0.5
  end
  RotDamping (0.98, 0.98, 0.98)
  Bounce friction=0.4 resilience=0.3 fric_min_vel=0.05 domain=Plane((0, 0, 0), (0, 1, 0))
  Move
end
group smoke capacity=2000
  source size=0.05
  Source rate=400 domain=Sphere((0.5, 2, -1), 0.3)
  RandomVelocity domain=Sphere((0, 0.5, 0), 0.4)
  KillOld age_limit=0.6
  Move
end
)";

const Track& blast_track() {
  static const Track track = [] {
    Result<sim::Script> script = sim::parse_script(kScript, "digest.txt");
    EXPECT_TRUE(script.ok()) << script.error().message;
    if (!script) return Track{};
    Result<Track> run = sim::simulate(*script, &torus_parts().scene, {});
    EXPECT_TRUE(run.ok()) << run.error().message;
    return run.ok() ? std::move(*run) : Track{};
  }();
  return track;
}

TEST(Digest, FractureOutput) {
  ASSERT_EQ(torus_parts().scene.parts.size(), 8u);
  Result<std::vector<std::uint8_t>> glb = io::encode_parts_scene(torus_parts().scene, io::GltfContainer::Glb);
  ASSERT_TRUE(glb.ok()) << glb.error().message;
  EXPECT_EQ(io::content_hash(*glb), kFractureDigest);
}

TEST(Digest, SimulateOutput) {
  ASSERT_EQ(blast_track().frames, 40);
  Result<std::vector<std::uint8_t>> glb =
      io::encode_animated_scene(torus_parts().scene, blast_track(), {}, io::GltfContainer::Glb);
  ASSERT_TRUE(glb.ok()) << glb.error().message;
  EXPECT_EQ(io::content_hash(*glb), kSimulateDigest);
  Result<std::string> pieces = io::format_piece_track(blast_track(), io::TrackFormat::Csv);
  Result<std::string> smoke = io::format_particle_track(blast_track(), io::TrackFormat::Csv);
  ASSERT_TRUE(pieces.ok() && smoke.ok());
  EXPECT_EQ(io::content_hash(as_bytes(*pieces + *smoke)), kTrackDigest);
}

TEST(Digest, RenderOutput) {
  render::RenderSettings settings;
  settings.width = 96;
  settings.height = 54;
  Result<std::unique_ptr<render::Renderer>> renderer = render::Renderer::create(settings);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  if ((*renderer)->device_description() != kRenderer)
    GTEST_SKIP() << "the render digest was taken on " << kRenderer << ", this is " << (*renderer)->device_description();
  RenderInput input{torus_parts().scene, blast_track(), {}, {}};
  ASSERT_TRUE((*renderer)->load(input, {}).ok());
  render::Camera camera;
  camera.eye = {4, 4, 5};
  camera.target = {0.5, 1, -1};
  camera.znear = 0.5;
  camera.zfar = 30;
  Result<FrameImage> frame = (*renderer)->render(12, camera);
  ASSERT_TRUE(frame.ok()) << frame.error().message;
  // The digest means something only if the frame shows the parts.
  std::size_t covered = 0;
  for (std::uint32_t id : frame->id) covered += id != 0;
  EXPECT_GT(covered, frame->id.size() / 20);
  std::vector<std::uint8_t> bytes;
  append(bytes, frame->rgba);
  append(bytes, frame->depth);
  append(bytes, frame->normal);
  append(bytes, frame->id);
  EXPECT_EQ(io::content_hash(bytes), kRenderDigest);
}

}  // namespace
}  // namespace shardkit::test
