#include "shardkit/sim/simulate.h"

#include <exception>
#include <numbers>

#include "parts_backend.h"
#include "shardkit/guard.h"
#include "shardkit/rotation.h"
#include "shardkit/value_range.h"
#include "simulation.h"

namespace shardkit::sim {
namespace {

using namespace detail;

int pieces_group(const Simulation& sim) {
  for (std::size_t i = 0; i < sim.group_count(); ++i)
    if (sim.group(i).pieces) return static_cast<int>(i);
  return -1;
}

// The parts' values against the ranges the rigid bodies need (value_range.h). The
// parts reader checks them already; this keeps a library caller's NaN or 3.4e38 from
// CGAL's convex hull, whose exact fallback (GMP's mpq_set_d) traps on non-finite
// numbers, and from mass properties that would overflow.
Status check_parts(const PartsScene& parts) {
  for (const Part& part : parts.parts) {
    const std::string name = "part '" + part.name + "'";
    for (std::size_t v = 0; v < part.mesh.positions.size(); ++v) {
      if (const char* problem = position_problem(part.mesh.positions[v]))
        return input_error(name + ": vertex " + std::to_string(v) + " " + problem);
    }
    const double derived[] = {part.mass, part.volume, part.area};
    if (!in_range(derived, 3, kDerivedRange) || !in_range(part.inertia.data(), 9, kDerivedRange))
      return input_error(name + ": mass, volume, area or inertia " + kDerivedRange.says);
    if (!in_range(part.centre_of_mass, kCoordinateRange))
      return input_error(name + ": centre of mass " + kCoordinateRange.says);
  }
  return {};
}

// The script's cameras at every frame: eye and target moved along the velocity for
// the frame's time, the rotation that turns local -z to the target with local +y up.
std::vector<CameraTrack> camera_tracks(const Script& script) {
  std::vector<CameraTrack> out;
  for (const CameraSpec& c : script.cameras) {
    CameraTrack t;
    t.name = c.name;
    t.yfov = c.fov_degrees * std::numbers::pi / 180;
    t.znear = c.znear;
    t.zfar = c.zfar;
    const Vec3 forward = normalized(c.target - c.eye);
    const Vec3 right = normalized(cross(forward, c.up));
    const Vec3 up = cross(right, forward);
    const Mat4 axes{right.x, right.y, right.z, 0, up.x, up.y, up.z, 0, -forward.x, -forward.y, -forward.z, 0, 0, 0, 0, 1};
    const Quat rotation = rotation_of(axes);
    for (int frame = 0; frame < script.frames; ++frame) {
      t.position.push_back(c.eye + c.velocity * (frame / script.fps));
      t.rotation.push_back(rotation);
    }
    out.push_back(std::move(t));
  }
  return out;
}

Result<Simulated> run(const Script& script, const PartsScene* parts, const SimulateSettings& settings) {
  if (parts)
    if (Status s = check_parts(*parts); !s) return s.error();
  const PartsScene empty;
  PartsBackend backend(parts ? *parts : empty, script.contacts ? &script.contact : nullptr, settings.threads);
  SimulationOptions options;
  options.seed = settings.seed;
  options.threads = settings.threads;  // 0: every hardware thread
  options.pieces = parts ? &backend : nullptr;
  Result<Simulation> created = Simulation::create(script, options);
  if (!created) return created.error();
  Simulation& sim = *created;
  const int pieces = pieces_group(sim);

  Simulated out;
  Track& track = out.track;
  track.fps = script.fps;
  track.frames = script.frames;
  for (int frame = 0; frame < script.frames; ++frame) {
    if (frame > 0)
      for (int s = 0; s < script.substeps; ++s) sim.step();
    if (parts) {
      if (pieces >= 0) backend.sync_from(sim.group(static_cast<std::size_t>(pieces)));
      backend.snapshot_into(track);
    }
    sim.snapshot_into(track);
    if (settings.on_progress) settings.on_progress(frame + 1, script.frames);
  }
  if (parts) out.colliders = backend.colliders();
  track.cameras = camera_tracks(script);
  return out;
}

}  // namespace

Result<Simulated> simulate_scene(const Script& script, const PartsScene* parts, const SimulateSettings& settings) {
  return guard(script.at.file, "simulating", [&] { return run(script, parts, settings); });
}

Result<Track> simulate(const Script& script, const PartsScene* parts, const SimulateSettings& settings) {
  Result<Simulated> done = simulate_scene(script, parts, settings);
  if (!done) return done.error();
  return std::move(done->track);
}

}  // namespace shardkit::sim
