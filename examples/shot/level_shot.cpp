#include "level_shot.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "ship.h"
#include "shardkit/mix64.h"

namespace shardkit::shot {
namespace {

constexpr double kGravity = 9.81;

// A number for the script, to 4 decimals without trailing zeros ("2", "-0.25"): what
// a reader edits, and the same text on every machine (std::to_chars is exact).
std::string number(double v) {
  if (std::fabs(v) < 5e-5) v = 0;  // no "-0"
  char text[64];
  char* end = std::to_chars(text, text + sizeof text, v, std::chars_format::fixed, 4).ptr;
  std::string s(text, end);
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}

std::string vec(Vec3 v) { return "(" + number(v.x) + ", " + number(v.y) + ", " + number(v.z) + ")"; }

// The ship's bounding box about its outline's centre.
Vec3 half_extent_of(const Mesh& mesh) {
  Vec3 h{0, 0, 0};
  for (const Vec3& p : mesh.positions) h = max_each(h, Vec3{std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
  return h;
}

// The enemies of the first level and of those that follow it by `nextlevel`, each
// with its launch time: a delay counts from the enemy before, across levels.
struct Launch {
  Enemy enemy;
  double time = 0;
};

Result<std::vector<Launch>> launches(const std::vector<Level>& levels, const ShotSettings& s) {
  if (s.first_level < 0 || std::size_t(s.first_level) >= levels.size())
    return input_error("level " + std::to_string(s.first_level + 1) + " does not exist: the file has " +
                       std::to_string(levels.size()));
  std::vector<Launch> out;
  double t = 0;
  for (std::size_t k = std::size_t(s.first_level); k < levels.size(); ++k) {
    for (const Enemy& e : levels[k].enemies) {
      t += e.delay * s.time_unit;
      out.push_back({e, t});
    }
    if (!levels[k].next_level) break;
  }
  if (out.empty()) return input_error("level " + std::to_string(s.first_level + 1) + " has no enemy");
  return out;
}

ShipPlan plan_ship(const Launch& l, const Mesh& mesh, const ShotSettings& s, std::size_t index) {
  ShipPlan p;
  p.type = l.enemy.type;
  p.line = l.enemy.line;
  p.launch = l.time;
  p.hit = l.time + s.hit_after;
  p.start = l.enemy.position - Vec3{0, 0, s.scroll * l.time};
  p.velocity = l.enemy.velocity - Vec3{0, 0, s.scroll};
  p.half_extent = half_extent_of(mesh);
  // The shot bursts inside a wing's root, alternately right and left: a blast outside
  // the hull pushes the pieces it reaches into the rest of the ship, which holds them.
  const double side = index % 2 == 0 ? 1 : -1;
  p.hit_point = p.start + p.velocity * s.hit_after + Vec3{side * 0.5 * p.half_extent.x, 0, 0};
  p.seeds = seeds_for(p.type);
  return p;
}

// Even-odd: whether (x, z) is inside the outline.
bool inside(const std::vector<Vec2>& outline, double x, double z) {
  bool in = false;
  for (std::size_t i = 0, j = outline.size() - 1; i < outline.size(); j = i++) {
    const Vec2 a = outline[i], b = outline[j];
    if ((a.y > z) != (b.y > z) && x < a.x + (z - a.y) * (b.x - a.x) / (b.y - a.y)) in = !in;
  }
  return in;
}

// Uniform inside the ship (its outline, the slab's middle four fifths): a seed outside
// it makes a cell that only grazes the hull, a sliver lighter than a gram that the
// contacts' margins cannot hold. Counter-based, so the seeds of ship i are the same
// whatever else the level holds; draw k is the k-th candidate, kept when inside.
void add_seeds(const ShipPlan& ship, std::size_t ship_index, std::uint64_t seed, std::vector<Vec3>& out) {
  const std::vector<Vec2> outline = ship_outline(ship.type);
  auto uniform = [&](std::uint64_t k, int axis) {
    return unit_interval_of(mix64(mix64(seed ^ 0x73686970ULL) + (std::uint64_t(ship_index) << 40) + k * 3 + axis));
  };
  const Vec3 h = ship.half_extent;
  int made = 0;
  for (std::uint64_t k = 0; made < ship.seeds && k < 100000; ++k) {
    const Vec3 p{(2 * uniform(k, 0) - 1) * h.x, (2 * uniform(k, 1) - 1) * 0.4 * ship_thickness(ship.type),
                 (2 * uniform(k, 2) - 1) * h.z};
    if (!inside(outline, p.x, p.z)) continue;
    out.push_back(ship.start + p);
    ++made;
  }
}

// Every ship's mesh moved to its start, its hull material by type and one canopy.
Model fleet_of(const std::vector<ShipPlan>& ships, const std::vector<Model>& models) {
  Model fleet;
  fleet.name = "fleet";
  std::vector<int> hull_of_type(3, -1);
  int canopy = -1;
  for (std::size_t k = 0; k < ships.size(); ++k) {
    const ShipPlan& ship = ships[k];
    const Model& m = models[k];
    int& hull = hull_of_type[int(ship.type)];
    if (hull < 0) hull = int(fleet.materials.size()), fleet.materials.push_back(m.materials[0]);
    if (canopy < 0) canopy = int(fleet.materials.size()), fleet.materials.push_back(m.materials[1]);
    const auto base = static_cast<std::uint32_t>(fleet.mesh.positions.size());
    for (const Vec3& v : m.mesh.positions) fleet.mesh.positions.push_back(v + ship.start);
    for (const auto& t : m.mesh.triangles) fleet.mesh.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    for (std::uint32_t material : m.mesh.triangle_material)
      fleet.mesh.triangle_material.push_back(std::uint32_t(material == 0 ? hull : canopy));
    fleet.mesh.corner_uvs.insert(fleet.mesh.corner_uvs.end(), m.mesh.corner_uvs.begin(), m.mesh.corner_uvs.end());
  }
  return fleet;
}

// A box about the ship from where it waits to where it is hit, padded by a quarter
// of its size: the pieces' centres stay in it until the hit.
std::string path_box(const ShipPlan& ship, double flight) {
  const Vec3 pad = ship.half_extent * 1.25;
  const Vec3 end = ship.start + ship.velocity * flight;
  return "Box(" + vec(min_each(ship.start, end) - pad) + ", " + vec(max_each(ship.start, end) + pad) + ")";
}

std::string ship_actions(const ShipPlan& ship, const ShotSettings& s) {
  const double dt = 1 / (s.fps * s.substeps);
  std::string out;
  out += "  # " + std::string(enemy_type_name(ship.type)) + " (level line " + std::to_string(ship.line) +
         "): waits at " + vec(ship.start) + ", flies from " + number(ship.launch) + " s, hit at " + number(ship.hit) +
         " s\n";
  out += "  during 0 " + number(ship.hit) + "\n    Jet " + path_box(ship, ship.hit - ship.launch) + " Point(" +
         vec({0, kGravity, 0}) + ")\n  end\n";
  // One step's Jet of v / dt is the velocity v.
  out += "  at " + number(ship.launch) + "\n    Jet " + path_box(ship, 0) + " Point(" + vec(ship.velocity * (1 / dt)) +
         ")\n  end\n";
  // epsilon 0.25: the pieces at the blast leave at about 10 units a second, not at
  // the 1 / r^2 of a point charge.
  out += "  at " + number(ship.hit) + "\n    Explosion center=" + vec(ship.hit_point) +
         " magnitude=1400 sigma=0.6 epsilon=0.25\n  end\n";
  return out;
}

std::string script_of(const ShotPlan& plan, const ShotSettings& s, const std::string& source) {
  Vec3 target{0, 0, 0};
  for (const ShipPlan& ship : plan.ships) {
    target = target + (ship.hit_point + Vec3{0, 0, s.scroll * ship.hit}) * (1.0 / double(plan.ships.size()));
  }
  std::string out;
  out += "# Written by level_to_shot from " + source + " (level " + std::to_string(s.first_level + 1) +
         "): each ship waits, flies along its\n# velocity from its launch, is hit and breaks into its glued Voronoi "
         "pieces, which fall,\n# trail smoke while they fly loose and land on the terrain. Edit freely.\n";
  out += "fps " + number(s.fps) + "\nduration " + number(plan.duration) + "\nsubsteps " + std::to_string(s.substeps) +
         "\nseed " + std::to_string(s.seed) + "\n";
  out += "contacts 1 friction=0.6 restitution=0.1 glue=400\n";
  out += "scenery " + s.terrain + "\n";
  out += "camera game eye=" + vec(s.eye) + " target=" + vec(target) + " fov=" + number(s.fov) +
         " velocity=" + vec({0, 0, -s.scroll}) + "\n\n";
  out += "group pieces\n  Gravity " + vec({0, -kGravity, 0}) +
         "\n  # Until its hit a ship's own Jet holds it up against Gravity.\n";
  for (const ShipPlan& ship : plan.ships) out += ship_actions(ship, s);
  out += "  Move\nend\n\n";
  out += "# Smoke from the pieces that broke loose while they fly faster than 2 units a second.\n";
  out += "group smoke capacity=40000\n"
         "  source velocity=Sphere((0, 0.4, 0), 0.3) color=(0.85, 0.8, 0.75) alpha=0.7 size=0.08\n"
         "  Source 800 Pieces(2.0, false)\n"
         "  Damping (0.5, 0.5, 0.5)\n"
         "  TargetColor (0.2, 0.2, 0.2) 0 0.6\n"
         "  TargetSize (0.5, 0.5, 0.5) 0.4\n"
         "  KillOld 1.5\n"
         "  Move\nend\n";
  return out;
}

}  // namespace

int seeds_for(EnemyType type) {
  switch (type) {
    case EnemyType::Interceptor: return 24;
    case EnemyType::Fighter: return 30;
    case EnemyType::Boss: return 36;
  }
  return 30;
}

Result<ShotPlan> plan_shot(const std::vector<Level>& levels, const ShotSettings& settings, const std::string& source) {
  Result<std::vector<Launch>> ls = launches(levels, settings);
  if (!ls) return ls.error();
  ShotPlan plan;
  std::vector<Model> models;  // one a ship, for its size and then the fleet
  for (std::size_t i = 0; i < ls->size(); ++i) {
    const Launch& l = (*ls)[i];
    models.push_back(ship_model(l.enemy.type));
    plan.ships.push_back(plan_ship(l, models.back().mesh, settings, i));
    add_seeds(plan.ships.back(), i, settings.seed, plan.seeds);
    plan.duration = std::max(plan.duration, plan.ships.back().hit + settings.settle);
  }
  plan.fleet = fleet_of(plan.ships, models);
  plan.script = script_of(plan, settings, source);
  return plan;
}

std::string seeds_text(const std::vector<Vec3>& seeds) {
  std::string out;
  for (const Vec3& s : seeds) out += number(s.x) + " " + number(s.y) + " " + number(s.z) + "\n";
  return out;
}

}  // namespace shardkit::shot
