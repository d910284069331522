// The action-list language: parse_script, then a few steps of what it says (binding the
// actions' arguments and running them), bounded so one input stays fast: at most 3
// frames of 2 substeps and 256 particles a group. The `pieces` group gets two cubes.
#include <algorithm>
#include <string_view>

#include "../fuzz_target.h"
#include "shardkit/sim/script.h"
#include "shardkit/sim/simulate.h"

namespace {

shardkit::Part cube_part(const char* name, shardkit::Vec3 centre) {
  shardkit::Part part;
  part.name = name;
  part.centre_of_mass = centre;
  for (int i = 0; i < 8; ++i)
    part.mesh.positions.push_back({(i & 1) ? 0.5 : -0.5, (i & 2) ? 0.5 : -0.5, (i & 4) ? 0.5 : -0.5});
  part.mesh.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                         {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  part.mesh.triangle_material.assign(12, 0);
  part.volume = part.mass = 1;
  part.inertia = {1.0 / 6, 0, 0, 0, 1.0 / 6, 0, 0, 0, 1.0 / 6};
  part.bbox_min = centre - shardkit::Vec3{0.5, 0.5, 0.5};
  part.bbox_max = centre + shardkit::Vec3{0.5, 0.5, 0.5};
  part.closed = true;
  return part;
}

const shardkit::PartsScene& two_cubes() {
  static const shardkit::PartsScene scene = [] {
    shardkit::PartsScene s;
    s.root_name = "cubes";
    s.materials.resize(1);
    s.parts = {cube_part("part_000", {-1, 0, 0}), cube_part("part_001", {1, 0, 0})};
    return s;
  }();
  return scene;
}

}  // namespace

SHARDKIT_FUZZ_TARGET(script) {
  using namespace shardkit;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  Result<sim::Script> script = sim::parse_script(text, "fuzz.txt");
  if (!script) return fuzz::require_clean_error(script.error(), "fuzz.txt");
  script->frames = std::min(script->frames, 3);
  script->substeps = std::min(script->substeps, 2);
  for (sim::GroupSpec& group : script->groups) group.capacity = std::min<std::size_t>(group.capacity, 256);
  sim::SimulateSettings settings;
  settings.threads = 1;
  Result<Track> track = sim::simulate(*script, &two_cubes(), settings);
  if (!track) fuzz::require(track.error().kind != ErrorKind::Internal, "internal error: " + track.error().message);
}
