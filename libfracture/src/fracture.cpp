#include "shardkit/fracture/fracture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <limits>
#include <mutex>
#include <optional>

#include "shardkit/guard.h"
#include "shardkit/mix64.h"
#include "shardkit/parallel.h"
#include "shardkit/timer.h"
#include "shardkit/value_range.h"

#include "adjacency.h"
#include "cells/seed_sampling.h"
#include "cells/voronoi_cut.h"
#include "components.h"
#include "exact_predicates.h"
#include "mass_properties.h"
#include "mesh_topology.h"
#include "cap_attributes.h"
#include "cap_simplify.h"
#include "plane_cut.h"
#include "slice_planes.h"
#include "weld.h"

namespace shardkit::fracture {
namespace {

using namespace detail;

// Phase timings for the report. Wall-clock time never reaches the parts.
class PhaseTimer {
 public:
  explicit PhaseTimer(std::vector<std::pair<std::string, double>>& out) : out_(out) {}
  void add(const std::string& phase, double ms) {
    for (auto& [name, total] : out_)
      if (name == phase) {
        total += ms;
        return;
      }
    out_.push_back({phase, ms});
  }
  template <class F>
  auto time(const std::string& phase, F&& f) {
    const SteadyTime start = now();
    if constexpr (std::is_void_v<decltype(f())>) {
      f();
      add(phase, ms_since(start));
    } else {
      auto value = f();
      add(phase, ms_since(start));
      return value;
    }
  }

 private:
  std::vector<std::pair<std::string, double>>& out_;
};

std::string format_plane(const Plane& p) {
  char text[160];
  std::snprintf(text, sizeof text, "%.17g,%.17g,%.17g,%.17g", p.a, p.b, p.c, p.d);
  return text;
}

std::string format_count(double n) {
  char text[32];
  std::snprintf(text, sizeof text, "%.0f", n);
  return text;
}

bool uses_cells(const FractureSettings& s) { return s.voronoi_count > 0 || !s.seed_points.empty(); }

Status validate_pattern(const FractureSettings& s) {
  const int modes = (s.voronoi_count > 0) + !s.seed_points.empty() + s.slices.has_value() + !s.planes.empty();
  if (modes > 1) return input_error("give one pattern: planes, Voronoi cells, seed points or slices");
  if (s.impact && s.voronoi_count == 0) return input_error("an impact needs a Voronoi seed count");
  if (s.impact && (!(s.impact->radius > 0) || !in_range(s.impact->radius, kCoordinateRange)))
    return input_error("the impact radius must be a positive number up to 1e18");
  if (s.impact && !in_range(s.impact->centre, kCoordinateRange)) return input_error("the impact point " + std::string(kCoordinateRange.says));
  for (std::size_t i = 0; i < s.seed_points.size(); ++i)
    if (const char* problem = position_problem(s.seed_points[i]))
      return input_error("seed point " + std::to_string(i + 1) + " " + problem);
  const std::size_t seeds = std::max(s.voronoi_count, s.seed_points.size());
  if (seeds > s.max_parts)
    return input_error(std::to_string(seeds) + " seeds make at least as many parts, more than the limit of " +
                       std::to_string(s.max_parts) + " (--max-parts)");
  double pieces = static_cast<double>(std::max<std::size_t>(seeds, 1));
  for (std::size_t n : s.level_counts) {
    if (n == 0) return input_error("every level count must be at least 1");
    pieces *= static_cast<double>(n);
  }
  if (!s.level_counts.empty() && seeds > 0 && pieces > static_cast<double>(s.max_parts))
    return input_error(std::to_string(s.level_counts.size() + 1) + " levels make at least " +
                       format_count(pieces) + " parts, more than the limit of " + std::to_string(s.max_parts) +
                       " (--max-parts)");
  if (s.slices) {
    const SliceGrid& g = *s.slices;
    double bricks = 1;
    for (unsigned n : g.counts) {
      if (n == 0) return input_error("slice counts must be at least 1");
      bricks *= n;
    }
    if (bricks > static_cast<double>(s.max_parts))
      return input_error("slices of " + std::to_string(g.counts[0]) + "x" + std::to_string(g.counts[1]) + "x" +
                         std::to_string(g.counts[2]) + " make more parts than the limit of " +
                         std::to_string(s.max_parts) + " (--max-parts)");
    if (!(g.jitter_degrees >= 0 && g.jitter_degrees < 90)) return input_error("the jitter angle must be in [0, 90) degrees");
    if (!(g.jitter_offset >= 0 && g.jitter_offset <= 0.5)) return input_error("the jitter offset must be in [0, 0.5] of the spacing");
  }
  return {};
}

// Triangles [begin, end): their vertex indices, positions, materials and UVs.
Status check_triangles(const Model& model, std::size_t begin, std::size_t end) {
  const Mesh& mesh = model.mesh;
  const std::size_t materials = std::max<std::size_t>(model.materials.size(), 1);
  for (std::size_t t = begin; t < end; ++t) {
    for (std::uint32_t v : mesh.triangles[t]) {
      if (v >= mesh.positions.size())
        return input_error("triangle " + std::to_string(t) + " uses vertex " + std::to_string(v) + " of " +
                           std::to_string(mesh.positions.size()));
      // The readers check this too; a library caller may not have used them, and a
      // NaN or a huge coordinate must never reach CGAL's predicates (value_range.h).
      if (const char* problem = position_problem(mesh.positions[v]))
        return input_error("vertex " + std::to_string(v) + " " + problem);
    }
    if (t < mesh.triangle_material.size() && mesh.triangle_material[t] >= materials)
      return input_error("triangle " + std::to_string(t) + " uses material " +
                         std::to_string(mesh.triangle_material[t]) + " of " + std::to_string(materials));
  }
  return {};
}

Status check_uvs(const Mesh& mesh, std::size_t begin, std::size_t end) {
  for (std::size_t c = 3 * begin; c < std::min(3 * end, mesh.corner_uvs.size()); ++c)
    if (!in_range(mesh.corner_uvs[c], kFloatRange))
      return input_error("triangle " + std::to_string(c / 3) + " corner " + std::to_string(c % 3) +
                         ": texture coordinate " + kFloatRange.says);
  return {};
}

// Blocks of triangles are checked in parallel; the first failing block (in order)
// gives the message, so it names what one pass in order would.
template <class Check>
Status check_in_blocks(std::size_t n, const Parallel& parallel, Check check) {
  for (Status& s : block_results<Status>(parallel, n, kFacesPerBlock, check))
    if (!s) return s;
  return {};
}

Status validate(const Model& model, const FractureSettings& settings, const Parallel& parallel) {
  const Mesh& mesh = model.mesh;
  const std::size_t n = mesh.triangles.size();
  if (n == 0) return input_error("the mesh has no faces");
  // Half-edges keep a face index in 31 bits (mesh_topology.cpp).
  if (n >= (std::size_t{1} << 31)) return input_error("the mesh has more than 2^31 - 1 triangles");
  auto triangles = [&](std::size_t begin, std::size_t end) { return check_triangles(model, begin, end); };
  if (Status s = check_in_blocks(n, parallel, triangles); !s) return s;
  if ((mesh.has_normals() && mesh.corner_normals.size() != 3 * n) || (mesh.has_uvs() && mesh.corner_uvs.size() != 3 * n))
    return internal_error("corner attributes do not match the triangle count");
  auto uvs = [&](std::size_t begin, std::size_t end) { return check_uvs(mesh, begin, end); };
  if (Status s = check_in_blocks(n, parallel, uvs); !s) return s;
  for (std::size_t i = 0; i < settings.planes.size(); ++i) {
    const Plane& p = settings.planes[i];
    std::string name = "plane " + std::to_string(i + 1) + " (" + format_plane(p) + ")";
    if (!std::isfinite(p.a) || !std::isfinite(p.b) || !std::isfinite(p.c) || !std::isfinite(p.d))
      return input_error(name + " has a non-finite coefficient");
    const double abcd[4] = {p.a, p.b, p.c, p.d};
    if (!in_range(abcd, 4, kCoordinateRange)) return input_error(name + " has a coefficient beyond 1e18");
    if (p.a == 0 && p.b == 0 && p.c == 0) return input_error(name + ": A, B and C are all zero");
  }
  if (Status s = validate_pattern(settings); !s) return s;
  if (!(settings.density > 0) || !std::isfinite(settings.density))
    return input_error("density must be a positive number");
  if (!(settings.cap_uv_scale > 0) || !std::isfinite(settings.cap_uv_scale))
    return input_error("cap UV scale must be a positive number");
  return {};
}

// Identical planes (either orientation) share an id, so vertices built on one are
// "on" the other exactly.
std::vector<std::uint32_t> canonical_plane_ids(const std::vector<Plane>& planes) {
  std::vector<std::uint32_t> ids(planes.size());
  for (std::size_t j = 0; j < planes.size(); ++j) {
    ids[j] = static_cast<std::uint32_t>(j);
    for (std::size_t i = 0; i < j; ++i)
      if (same_plane(planes[i], planes[j])) {
        ids[j] = ids[i];
        break;
      }
  }
  return ids;
}

// Edge-connected groups of cap triangles, counted per plane: the two caps of a corner
// piece meet along an edge but are two caps. Then every cap gets the one interior
// material.
std::size_t count_caps_and_unify(WorkMesh& m, std::uint32_t cap_base) {
  std::vector<std::uint32_t> caps, labels;
  for (std::uint32_t f = 0; f < m.triangles.size(); ++f)
    if (m.materials[f] >= cap_base) caps.push_back(f);
  std::stable_sort(caps.begin(), caps.end(), [&](std::uint32_t a, std::uint32_t b) { return m.materials[a] < m.materials[b]; });
  std::size_t count = 0;
  for (std::size_t i = 0; i < caps.size();) {
    std::size_t j = i;
    while (j < caps.size() && m.materials[caps[j]] == m.materials[caps[i]]) ++j;
    std::vector<std::uint32_t> same_plane(caps.begin() + i, caps.begin() + j);
    count += label_components(m.triangles, same_plane, m.positions.size(), labels);
    i = j;
  }
  for (std::uint32_t f : caps) m.materials[f] = cap_base;
  return count;
}

Part make_part(WorkMesh&& m, const FractureSettings& settings, const std::vector<Plane>& planes,
               std::uint32_t cap_material, const Parallel& parallel) {
  Part part;
  part.closed = m.closed;
  MassProperties mp = mass_properties(m.positions, m.triangles, {}, parallel);
  part.area = mp.area;
  constexpr double inf = std::numeric_limits<double>::infinity();
  part.bbox_min = {inf, inf, inf};
  part.bbox_max = {-inf, -inf, -inf};
  for (const Vec3& p : m.positions)
    for (int k = 0; k < 3; ++k) {
      part.bbox_min[k] = std::min(part.bbox_min[k], p[k]);
      part.bbox_max[k] = std::max(part.bbox_max[k], p[k]);
    }
  if (part.closed) {
    part.volume = mp.volume;
    part.mass = mp.volume * settings.density;
    for (int i = 0; i < 9; ++i) part.inertia[i] = mp.inertia[i] * settings.density;
    part.centre_of_mass = mp.centroid;
  } else {
    // An open surface encloses no volume: no mass, pivot at the bounding-box centre.
    part.centre_of_mass = (part.bbox_min + part.bbox_max) * 0.5;
  }
  for (const Plane& p : planes) part.planes.push_back({p.a, p.b, p.c, p.d});
  part.cap_count = static_cast<int>(count_caps_and_unify(m, cap_material));
  for (Vec3& p : m.positions) p = p - part.centre_of_mass;  // in place: no second array
  part.mesh.positions = std::move(m.positions);
  part.mesh.triangles = std::move(m.triangles);
  part.mesh.triangle_material = std::move(m.materials);
  part.mesh.corner_normals = std::move(m.corner_normals);
  part.mesh.corner_uvs = std::move(m.corner_uvs);
  return part;
}

// Parts in a documented, input-independent order: by level, then centre of mass (x,
// then y, then z), then volume; ties keep the order in which cutting produced them.
// Neighbour indices follow the parts to their new places.
void order_parts(std::vector<Part>& parts) {
  std::vector<std::uint32_t> order(parts.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t i, std::uint32_t j) {
    const Part &a = parts[i], &b = parts[j];
    const Vec3 &p = a.centre_of_mass, &q = b.centre_of_mass;
    if (a.level != b.level) return a.level < b.level;  // parents before their pieces
    if (p.x != q.x) return p.x < q.x;
    if (p.y != q.y) return p.y < q.y;
    if (p.z != q.z) return p.z < q.z;
    return a.volume < b.volume;
  });
  std::vector<int> place(parts.size());
  for (std::uint32_t k = 0; k < order.size(); ++k) place[order[k]] = static_cast<int>(k);
  std::vector<Part> sorted;
  sorted.reserve(parts.size());
  for (std::uint32_t i : order) sorted.push_back(std::move(parts[i]));
  parts = std::move(sorted);
  for (Part& p : parts) {
    if (p.parent >= 0) p.parent = place[p.parent];
    for (Part::Neighbour& n : p.neighbours) n.part = place[n.part];
    std::sort(p.neighbours.begin(), p.neighbours.end(), [](const auto& a, const auto& b) { return a.part < b.part; });
  }
  for (std::size_t i = 0; i < parts.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "part_%03zu", i);
    parts[i].name = name;
  }
}

// Splits a side into its solids. Every solid of a side touches the plane, so it has
// a cap loop of its own: a connected closed part cut with one clean loop on a side
// leaves that side one solid, and its topology need not be worked out again (half of
// a single cut's components phase).
Solids side_solids(WorkMesh&& side, bool one_solid, const Parallel& parallel) {
  if (!one_solid) return split_into_solids(std::move(side));
  Solids out;
  out.meshes.push_back(extract_triangles(side, {}, parallel));
  out.meshes.back().closed = true;
  return out;
}

// The two sides of a cut are independent, so a large cut splits them as two jobs.
// Results land in fixed slots: the output does not depend on the timing.
std::pair<Solids, Solids> split_sides(CutResult&& cut, bool connected_closed, const Parallel& parallel) {
  constexpr std::size_t kWorthAJob = 20000;  // triangles
  const bool small = cut.positive.triangles.size() + cut.negative.triangles.size() < kWorthAJob;
  const bool clean = connected_closed && cut.open_chains == 0 && cut.cap_defects == 0;
  Solids sides[2];
  WorkMesh* meshes[2] = {&cut.positive, &cut.negative};
  const bool one[2] = {clean && cut.positive_loops == 1, clean && cut.negative_loops == 1};
  auto split = [&](std::size_t i) { sides[i] = side_solids(std::move(*meshes[i]), one[i], parallel); };
  if (small) split(0), split(1);
  else parallel.for_each(2, split);
  return {std::move(sides[0]), std::move(sides[1])};
}

// Fixed blocks of triangles, summed in block order: the same bits for any thread count.
double surface_area(const WorkMesh& mesh, const Parallel& parallel) {
  double area = 0;
  for (double a : block_results<double>(parallel, mesh.triangles.size(), kFacesPerBlock, [&](std::size_t b, std::size_t e) {
         double sum = 0;
         for (std::size_t i = b; i < e; ++i) {
           const Triangle& t = mesh.triangles[i];
           sum += 0.5 * length(cross(mesh.positions[t[1]] - mesh.positions[t[0]], mesh.positions[t[2]] - mesh.positions[t[0]]));
         }
         return sum;
       }))
    area += a;
  return area;
}

// The box of the corners' positions (unused vertices left out), block by block.
void corner_box(const Mesh& mesh, const Parallel& parallel, Vec3& lo, Vec3& hi) {
  const auto boxes = block_results<std::pair<Vec3, Vec3>>(
      parallel, mesh.triangles.size(), kFacesPerBlock, [&](std::size_t begin, std::size_t end) {
        Vec3 a = mesh.positions[mesh.triangles[begin][0]], b = a;
        for (std::size_t i = begin; i < end; ++i)
          for (std::uint32_t v : mesh.triangles[i]) a = min_each(a, mesh.positions[v]), b = max_each(b, mesh.positions[v]);
        return std::pair{a, b};
      });
  lo = boxes[0].first;
  hi = boxes[0].second;
  for (const auto& [a, b] : boxes) lo = min_each(lo, a), hi = max_each(hi, b);
}

void describe_input(const Model& model, const WeldStats& weld, const Solids& solids, const Parallel& parallel,
                    FractureOutput& out) {
  InputDiagnostics& d = out.input;
  d.input_triangles = model.mesh.triangles.size();
  d.welded_vertices = weld.merged_vertices;
  d.unreferenced_vertices = weld.unreferenced_vertices;
  d.degenerate_triangles = weld.degenerate_triangles;
  d.open_boundary_edges = solids.edges.boundary;
  d.non_manifold_edges = solids.edges.non_manifold;
  d.closed = solids.edges.closed();
  d.reoriented_shells = solids.flipped;
  d.volume = solids.volume;
  corner_box(model.mesh, parallel, d.bbox_min, d.bbox_max);  // validate() made sure of a triangle
  if (weld.degenerate_triangles > 0)
    out.warnings.push_back(std::to_string(weld.degenerate_triangles) +
                           " degenerate triangles (a repeated vertex after welding) were dropped");
  if (solids.flipped > 0)
    out.warnings.push_back(std::to_string(solids.flipped) + " inside-out shells were flipped to face outward");
  if (!d.closed)
    out.warnings.push_back("the mesh is not closed (" + std::to_string(d.open_boundary_edges) + " open edges, " +
                           std::to_string(d.non_manifold_edges) +
                           " non-manifold edges): it is cut as a surface and capped only where cut loops close");
}

// The input's centre of mass from its parts: they partition the solid, so the
// volume-weighted mean of their centres is the whole's (exact up to rounding).
void set_centre_of_mass(FractureOutput& out, const std::vector<char>& leaf) {
  if (!out.input.closed || out.part_volume_sum <= 0) return;
  Vec3 weighted{};
  for (std::size_t i = 0; i < out.scene.parts.size(); ++i)
    if (leaf[i]) weighted = weighted + out.scene.parts[i].centre_of_mass * out.scene.parts[i].volume;
  out.input.centre_of_mass = weighted * (1.0 / out.part_volume_sum);
  out.input.has_centre_of_mass = true;
}

PartsScene make_scene(const Model& model, const FractureSettings& settings, std::uint32_t cap_material) {
  PartsScene scene;
  scene.root_name = model.name;
  scene.materials = model.materials;
  if (scene.materials.empty()) scene.materials.push_back(Material{.name = "default"});
  scene.images = model.images;
  Material interior;
  interior.name = settings.interior_material_name;
  interior.base_color = {settings.interior_color[0], settings.interior_color[1], settings.interior_color[2], 1.0};
  interior.roughness = 0.9;
  scene.materials.push_back(interior);
  scene.interior_material = static_cast<int>(cap_material);
  return scene;
}

// One part cut by one plane, with what the report needs from it. Parts of one plane
// are cut as independent jobs; their slots are joined in part order afterwards.
struct PartCut {
  std::vector<WorkMesh> solids;  // the part itself when the plane missed it
  std::size_t open_chains = 0, cap_defects = 0;
  double cut_ms = 0, cap_ms = 0, components_ms = 0;
};

// `precut`: the part's cut by this plane, made already (the input's first cut, made
// while its topology was worked out; its time is counted there).
PartCut cut_part(WorkMesh&& part, std::uint32_t plane, std::uint32_t plane_id, std::uint32_t cap_material,
                 const FractureSettings& settings, const Parallel& parallel, CutResult* precut = nullptr) {
  PartCut out;
  // split_into_solids made every part one edge-connected solid (with its voids).
  const bool connected_closed = part.closed;
  CutResult cut = precut ? std::move(*precut)
                         : cut_by_plane(part, settings.planes[plane], plane_id, plane, CapStyle{cap_material + plane}, parallel);
  out.cut_ms = precut ? 0 : cut.cut_ms;
  out.cap_ms = precut ? 0 : cut.cap_ms;
  out.open_chains = cut.open_chains;
  out.cap_defects = cut.cap_defects;
  if (!cut.crossed) {
    out.solids.push_back(std::move(part));
    return out;
  }
  SteadyTime start = now();
  auto [positive, negative] = split_sides(std::move(cut), connected_closed, parallel);
  for (auto* side : {&positive, &negative})
    for (WorkMesh& solid : side->meshes) out.solids.push_back(std::move(solid));
  out.components_ms = ms_since(start);
  start = now();
  for (WorkMesh& solid : out.solids) simplify_caps(solid, cap_material, settings.planes);
  out.cap_ms += ms_since(start);
  return out;
}

Error too_many_parts(std::size_t parts, const std::string& after, std::size_t limit) {
  return input_error(after + " makes " + std::to_string(parts) + " parts, more than the limit of " +
                     std::to_string(limit) + " (--max-parts)");
}

// Reports progress in planes, interpolated over each plane's parts. Jobs finish in
// any order, so the count is shared and the callback runs under a lock.
class CutProgress {
 public:
  CutProgress(const FractureSettings& settings, std::size_t planes) : settings_(settings), planes_(planes) {}
  void part_done(std::size_t plane, std::size_t parts) {
    if (!settings_.on_progress) return;
    std::lock_guard lock(mutex_);
    ++done_in_plane_;
    settings_.on_progress(plane * parts + done_in_plane_, planes_ * parts);
  }
  void next_plane() { done_in_plane_ = 0; }

 private:
  const FractureSettings& settings_;
  std::size_t planes_, done_in_plane_ = 0;
  std::mutex mutex_;
};

// The planes a part's extras list: those that cut it (plane mode), or those its caps
// lie on (cell mode, where nothing is recorded in cut_by).
std::vector<Plane> planes_listed(const WorkMesh& part, const std::vector<Plane>& cap_planes,
                                 const std::vector<Plane>& planes, std::uint32_t cap_material) {
  std::vector<Plane> listed;
  for (std::uint32_t i : part.cut_by) listed.push_back(planes[i]);
  if (!part.cut_by.empty()) return listed;
  std::vector<std::uint8_t> used(cap_planes.size(), 0);
  for (std::uint32_t m : part.materials)
    if (m >= cap_material && m - cap_material < used.size()) used[m - cap_material] = 1;
  for (std::size_t k = 0; k < cap_planes.size(); ++k)
    if (used[k]) listed.push_back(cap_planes[k]);
  return listed;
}

// Where each part sits in the fracture hierarchy (all level 1, no parent, without
// --levels).
struct PartTree {
  std::vector<int> level, parent;
  std::vector<char> leaf;
  void add(int lvl, int par) {
    level.push_back(lvl);
    parent.push_back(par);
    leaf.push_back(1);
    if (par >= 0) leaf[par] = 0;
  }
};

// The parts with their neighbours, attributes and mass properties, ordered and
// summed into the output. Parts with pieces of their own keep their mass properties
// but no mesh; neighbours are between leaves.
void finish_parts(std::vector<WorkMesh>& parts, const std::vector<std::vector<Plane>>& part_planes,
                  const CapGroups& groups, const PartTree& tree, const FractureSettings& settings,
                  std::uint32_t cap_material, const Parallel& parallel, PhaseTimer& timer, FractureOutput& out) {
  timer.time("attributes", [&] {
    parallel.for_each(parts.size(), [&](std::size_t i) {
      if (tree.leaf[i]) complete_attributes(parts[i], cap_material, part_planes[i], settings.cap_uv_scale, parallel);
    });
  });
  const auto shared = timer.time("neighbours", [&] { return shared_cap_areas(parts, cap_material, groups, tree.leaf, parallel); });
  // Contacts below 2^-30 of the input's box diagonal squared are no faces: the seeds'
  // untying move (cells/voronoi_cut.cpp, 2^-40 of the diagonal) turns a line where four cells
  // met into a sliver face that wide and up to the diagonal long. The same bound on
  // both sides keeps the relation symmetric.
  const Vec3 box = out.input.bbox_max - out.input.bbox_min;
  const double least_area = std::ldexp(dot(box, box), -30);
  timer.time("mass", [&] {
    out.scene.parts.resize(parts.size());
    parallel.for_each(parts.size(), [&](std::size_t i) {
      const std::vector<Plane> cut_by = planes_listed(parts[i], part_planes[i], settings.planes, cap_material);
      Part& part = out.scene.parts[i];
      part = make_part(std::move(parts[i]), settings, cut_by, cap_material, parallel);
      for (const auto& [other, area] : shared[i])
        if (area > least_area) part.neighbours.push_back({static_cast<int>(other), area});
      part.level = tree.level[i];
      part.parent = tree.parent[i];
      if (!tree.leaf[i]) part.mesh = Mesh{};
    });
    order_parts(out.scene.parts);
  });
  std::vector<char> leaf(out.scene.parts.size(), 1);
  for (const Part& p : out.scene.parts)
    if (p.parent >= 0) leaf[p.parent] = 0;
  std::size_t inverted = 0;
  for (std::size_t i = 0; i < out.scene.parts.size(); ++i) {
    const Part& p = out.scene.parts[i];
    if (!leaf[i]) continue;
    out.part_volume_sum += p.volume;
    inverted += p.closed && p.volume < 0;
  }
  if (inverted > 0)
    out.warnings.push_back(std::to_string(inverted) +
                           " closed parts have negative volume: slivers where the mesh intersects itself");
  if (out.input.closed && out.input.volume != 0)
    out.volume_error = std::fabs(out.part_volume_sum - out.input.volume) / std::fabs(out.input.volume);
  set_centre_of_mass(out, leaf);
}

// One part broken into the Voronoi cells of `count` seeds in its volume. Its caps
// stay caps: they keep their planes (materials cap_material + k) and the new caps
// follow them, so a leaf lists its parent's planes, then its own.
struct Refracture {
  std::vector<WorkMesh> pieces;
  std::vector<std::vector<Plane>> planes;
  std::vector<std::vector<std::uint32_t>> groups;  // new faces numbered from 0
  std::vector<Plane> face_planes;
  std::string error;
};

Refracture refracture(const WorkMesh& part, const std::vector<Plane>& planes, const std::vector<std::uint32_t>& groups,
                      std::size_t count, std::uint64_t seed, std::uint32_t cap_material) {
  Refracture out;
  const Parallel one(1);  // parts run in parallel, each on one thread
  SeedSample sample = sample_seeds({part}, true, count, seed, std::nullopt);
  if (!sample.error.empty()) {
    out.error = sample.error;
    return out;
  }
  CellMeshes cells = cut_into_cells({part}, sample.seeds, cap_material + static_cast<std::uint32_t>(planes.size()), one);
  out.face_planes = std::move(cells.face_planes);
  for (std::size_t c = 0; c < cells.cells.size(); ++c)
    for (WorkMesh& piece : split_into_solids(std::move(cells.cells[c])).meshes) {
      out.pieces.push_back(std::move(piece));
      std::vector<Plane> p = planes;
      p.insert(p.end(), cells.cap_planes[c].begin(), cells.cap_planes[c].end());
      out.planes.push_back(std::move(p));
      std::vector<std::uint32_t> g = groups;
      for (std::uint32_t f : cells.cap_faces[c]) g.push_back(f | 0x80000000u);  // new: renumbered by the caller
      out.groups.push_back(std::move(g));
    }
  return out;
}

// Levels 2 and on: every closed leaf of the last level broken again with the next
// count, each part as its own job with a seed of (seed, level, part).
Status add_levels(std::vector<WorkMesh>& parts, std::vector<std::vector<Plane>>& part_planes, CapGroups& groups,
                  PartTree& tree, const FractureSettings& settings, std::uint32_t cap_material, const Parallel& parallel,
                  PhaseTimer& timer) {
  std::vector<std::size_t> last(parts.size());
  for (std::size_t i = 0; i < parts.size(); ++i) last[i] = i;
  for (std::size_t l = 0; l < settings.level_counts.size(); ++l) {
    const int level = static_cast<int>(l) + 2;
    std::vector<Refracture> results(last.size());
    std::mutex progress_lock;
    std::size_t done = 0;
    timer.time("levels", [&] {
      parallel.for_each(last.size(), [&](std::size_t k) {
        const std::size_t i = last[k];
        if (!parts[i].closed) return;  // an open surface has no volume to seed
        const std::uint64_t seed = mix64(mix64(mix64(settings.seed) ^ static_cast<std::uint64_t>(level)) ^ i);
        results[k] = refracture(parts[i], part_planes[i], groups.group_of_material[i], settings.level_counts[l], seed,
                                cap_material);
        if (settings.on_progress) {
          std::lock_guard lock(progress_lock);
          settings.on_progress(++done, last.size());
        }
      });
    });
    std::vector<std::size_t> next;
    for (std::size_t k = 0; k < last.size(); ++k) {
      Refracture& r = results[k];
      if (!r.error.empty()) return input_error("level " + std::to_string(level) + ": " + r.error);
      const std::uint32_t face_base = static_cast<std::uint32_t>(groups.group_planes.size());
      groups.group_planes.insert(groups.group_planes.end(), r.face_planes.begin(), r.face_planes.end());
      for (std::size_t p = 0; p < r.pieces.size(); ++p) {
        for (std::uint32_t& g : r.groups[p])
          if (g & 0x80000000u) g = face_base + (g & 0x7fffffffu);
        next.push_back(parts.size());
        tree.add(level, static_cast<int>(last[k]));
        parts.push_back(std::move(r.pieces[p]));
        part_planes.push_back(std::move(r.planes[p]));
        groups.group_of_material.push_back(std::move(r.groups[p]));
      }
      if (parts.size() > settings.max_parts)
        return too_many_parts(parts.size(), "level " + std::to_string(level), settings.max_parts);
    }
    last = std::move(next);
  }
  return {};
}

// A plane's parts are cut as parallel jobs, each timing its own cut, cap and
// components. The report's phases are wall-clock, so they add up to the run: the
// plane's wall time is shared among the three in the jobs' proportions.
void add_wall_shares(PhaseTimer& timer, double wall_ms, const std::vector<PartCut>& cuts) {
  double cut = 0, cap = 0, components = 0;
  for (const PartCut& c : cuts) cut += c.cut_ms, cap += c.cap_ms, components += c.components_ms;
  const double busy = cut + cap + components;
  const double scale = busy > 0 ? wall_ms / busy : 0;
  timer.add("cut", cut * scale + (busy > 0 ? 0 : wall_ms));
  timer.add("cap", cap * scale);
  timer.add("components", components * scale);
}

// Cuts the parts by the planes in order; the parts end with cap materials
// cap_material + plane index.
Status cut_by_planes(std::vector<WorkMesh>& parts, const FractureSettings& settings, std::uint32_t cap_material,
                     const Parallel& parallel, PhaseTimer& timer, FractureOutput& out, CutResult* precut) {
  const std::vector<std::uint32_t> plane_ids = canonical_plane_ids(settings.planes);
  CutProgress progress(settings, settings.planes.size());
  for (std::uint32_t i = 0; i < settings.planes.size(); ++i) {
    std::vector<PartCut> cuts(parts.size());
    progress.next_plane();
    const SteadyTime start = now();
    parallel.for_each(parts.size(), [&](std::size_t k) {
      cuts[k] = cut_part(std::move(parts[k]), i, plane_ids[i], cap_material, settings, parallel,
                         i == 0 && k == 0 ? precut : nullptr);
      progress.part_done(i, parts.size());
    });
    add_wall_shares(timer, ms_since(start), cuts);
    std::vector<WorkMesh> next;
    for (PartCut& cut : cuts) {
      out.open_cut_chains += cut.open_chains;
      if (cut.cap_defects > 0)
        out.warnings.push_back("plane " + std::to_string(i + 1) + ": " + std::to_string(cut.cap_defects) +
                               " cap points were added where cut loops cross (the mesh intersects itself)");
      for (WorkMesh& solid : cut.solids) next.push_back(std::move(solid));
    }
    parts = std::move(next);
    if (parts.size() > settings.max_parts)
      return too_many_parts(parts.size(), "plane " + std::to_string(i + 1), settings.max_parts);
  }
  if (out.open_cut_chains > 0)
    out.warnings.push_back(std::to_string(out.open_cut_chains) +
                           " cut chains end on an open boundary of the mesh and were left uncapped");
  return {};
}

// Plane mode's cap groups: a part's cap material k is plane k, grouped with every
// identical plane.
CapGroups plane_groups(const std::vector<WorkMesh>& parts, const std::vector<Plane>& planes) {
  CapGroups groups;
  const std::vector<std::uint32_t> ids = canonical_plane_ids(planes);
  groups.group_planes = planes;
  groups.group_of_material.assign(parts.size(), ids);
  return groups;
}

// In plane mode cap material k is plane k in every part.
std::vector<std::vector<Plane>> planes_of_parts(const std::vector<WorkMesh>& parts, const std::vector<Plane>& planes) {
  return std::vector<std::vector<Plane>>(parts.size(), planes);
}

// The seeds of a cell pattern: given ones with repeats dropped (the first kept), or
// sampled in the volume.
Result<std::vector<Vec3>> cell_seeds(const std::vector<WorkMesh>& solids, const FractureSettings& settings,
                                     FractureOutput& out) {
  if (settings.seed_points.empty()) {
    SeedSample sample = sample_seeds(solids, out.input.closed, settings.voronoi_count, settings.seed,
                                     settings.impact ? std::optional<ImpactCluster>({settings.impact->centre, settings.impact->radius})
                                                     : std::nullopt);
    if (!sample.error.empty()) return input_error(sample.error);
    if (!out.input.closed)
      out.warnings.push_back("the mesh is not closed, so the seeds are spread over its bounding box");
    return std::move(sample.seeds);
  }
  std::vector<std::uint32_t> order(settings.seed_points.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  auto key = [&](std::uint32_t i) { const Vec3& p = settings.seed_points[i]; return std::tie(p.x, p.y, p.z); };
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return key(a) < key(b); });
  std::vector<std::uint8_t> keep(order.size(), 1);
  for (std::size_t k = 1; k < order.size(); ++k)
    if (key(order[k]) == key(order[k - 1])) keep[order[k]] = 0, ++out.duplicate_seeds;
  std::vector<Vec3> seeds;
  for (std::uint32_t i = 0; i < keep.size(); ++i)
    if (keep[i]) seeds.push_back(settings.seed_points[i]);
  if (out.duplicate_seeds > 0)
    out.warnings.push_back(std::to_string(out.duplicate_seeds) + " repeated seed points were dropped");
  return seeds;
}

// Cell mode: each input solid cut into the Voronoi cells of the seeds, each piece
// split into its connected parts.
Status cut_into_cell_parts(std::vector<WorkMesh>& parts, std::vector<std::vector<Plane>>& part_planes,
                           CapGroups& groups, const FractureSettings& settings, std::uint32_t cap_material,
                           const Parallel& parallel, PhaseTimer& timer, FractureOutput& out) {
  const std::vector<WorkMesh> solids = std::move(parts);
  parts.clear();
  Result<std::vector<Vec3>> seeds = timer.time("seeds", [&] { return cell_seeds(solids, settings, out); });
  if (!seeds) return seeds.error();
  out.seeds = seeds->size();
  CellMeshes cells = cut_into_cells(solids, *seeds, cap_material, parallel, settings.on_progress);
  if (out.input.closed && !settings.seed_points.empty())
    for (std::uint8_t inside : cells.seed_inside) out.seeds_outside += !inside;
  if (out.seeds_outside > 0)
    out.warnings.push_back(std::to_string(out.seeds_outside) + " seed points lie outside the mesh");
  for (const auto& [phase, ms] : cells.timings_ms) timer.add(phase, ms);
  out.open_cut_chains += cells.open_chains;
  if (cells.open_chains > 0)
    out.warnings.push_back(std::to_string(cells.open_chains) +
                           " cut chains end on an open boundary of the mesh (or run on into another cell face) "
                           "and were left uncapped");
  if (cells.winding_conflicts > 0 || cells.cap_defects > 0)
    out.warnings.push_back(std::to_string(cells.winding_conflicts + cells.cap_defects) +
                           " cap inconsistencies where the mesh intersects itself or touches a cell corner");
  groups.group_planes = cells.face_planes;
  std::vector<Solids> pieces = timer.time("components", [&] {
    std::vector<Solids> s(cells.cells.size());
    parallel.for_each(s.size(), [&](std::size_t c) { s[c] = split_into_solids(std::move(cells.cells[c])); });
    return s;
  });
  for (std::size_t c = 0; c < pieces.size(); ++c)
    for (WorkMesh& solid : pieces[c].meshes) {
      parts.push_back(std::move(solid));
      part_planes.push_back(cells.cap_planes[c]);
      groups.group_of_material.push_back(cells.cap_faces[c]);
    }
  if (parts.size() > settings.max_parts)
    return too_many_parts(parts.size(), "the cells", settings.max_parts);
  std::size_t open = 0;
  for (const WorkMesh& p : parts) open += !p.closed;
  if (out.input.closed && open > 0)
    out.warnings.push_back(std::to_string(open) +
                           " parts are not closed: the mesh intersects itself where the cells cut it");
  return {};
}

// The input's solids. With explicit planes and more than one thread, the first
// plane's cut of the whole welded mesh runs beside the topology pass: when the input
// turns out to be one solid that is that mesh unchanged (the usual case), that cut is
// exactly the one the first plane would make of it, and is kept in `precut`;
// otherwise it is dropped and costs only the other core's time. The shared wall time
// is split among the phases in the jobs' proportions, as a plane's jobs are.
Solids input_solids(WorkMesh&& mesh, const FractureSettings& settings, std::uint32_t cap_material,
                    const Parallel& parallel, PhaseTimer& timer, std::optional<CutResult>& precut) {
  if (settings.planes.empty() || parallel.threads() < 2)
    return timer.time("components", [&] { return split_into_solids(std::move(mesh), true, parallel); });
  const SteadyTime start = now();
  Topology topology;
  CutResult cut;
  double topology_ms = 0;
  const std::uint32_t plane_id = canonical_plane_ids(settings.planes)[0];
  parallel.for_each(2, [&](std::size_t job) {
    const SteadyTime job_start = now();
    if (job == 0) {
      topology = analyze_topology(mesh.triangles, mesh.positions.size(), parallel);
      topology_ms = ms_since(job_start);
    } else {
      cut = cut_by_plane(mesh, settings.planes[0], plane_id, 0, CapStyle{cap_material}, parallel);
    }
  });
  const double busy = topology_ms + cut.cut_ms + cut.cap_ms, wall = ms_since(start);
  const double scale = busy > 0 ? wall / busy : 0;
  timer.add("components", topology_ms * scale);
  timer.add("cut", cut.cut_ms * scale);
  timer.add("cap", cut.cap_ms * scale);
  Solids solids = timer.time("components", [&] { return split_into_solids(std::move(mesh), true, parallel, &topology); });
  if (solids.whole) precut = std::move(cut);
  return solids;
}

Result<FractureOutput> run(const Model& model, const FractureSettings& given) {
  const Parallel parallel(given.threads);
  if (Status s = validate(model, given, parallel); !s) return s.error();
  FractureOutput out;
  PhaseTimer timer(out.timings_ms);

  WeldStats weld;
  WorkMesh mesh = timer.time("weld", [&] { return weld_exact(model.mesh, weld, parallel); });
  if (mesh.triangles.empty()) return input_error("the mesh has no faces left after dropping degenerate triangles");
  out.input.area = surface_area(mesh, parallel);
  // Cap triangles carry material cap_material + k until the parts are final: plane k
  // in plane mode, the part's own cap plane k in cell mode.
  const std::uint32_t cap_material = static_cast<std::uint32_t>(std::max<std::size_t>(model.materials.size(), 1));
  std::optional<CutResult> precut;
  Solids input = input_solids(std::move(mesh), given, cap_material, parallel, timer, precut);
  describe_input(model, weld, input, parallel, out);
  std::vector<WorkMesh> parts = std::move(input.meshes);
  if (parts.size() > given.max_parts)
    return too_many_parts(parts.size(), "the input's separate solids", given.max_parts);

  FractureSettings settings = given;
  if (settings.slices) settings.planes = slice_planes(*settings.slices, out.input.bbox_min, out.input.bbox_max, settings.seed);
  out.planes_used = settings.planes;
  std::vector<std::vector<Plane>> part_planes;
  CapGroups groups;
  if (uses_cells(settings)) {
    if (Status s = cut_into_cell_parts(parts, part_planes, groups, settings, cap_material, parallel, timer, out); !s)
      return s.error();
  } else {
    if (Status s = cut_by_planes(parts, settings, cap_material, parallel, timer, out, precut ? &*precut : nullptr); !s)
      return s.error();
    groups = plane_groups(parts, settings.planes);
    part_planes = planes_of_parts(parts, settings.planes);
  }
  PartTree tree;
  for (std::size_t i = 0; i < parts.size(); ++i) tree.add(1, -1);
  if (Status s = add_levels(parts, part_planes, groups, tree, settings, cap_material, parallel, timer); !s)
    return s.error();
  out.scene = make_scene(model, settings, cap_material);
  finish_parts(parts, part_planes, groups, tree, settings, cap_material, parallel, timer, out);
  return out;
}

}  // namespace

Result<FractureOutput> fracture_model(const Model& model, const FractureSettings& settings) {
  return guard("", "cutting", [&] { return run(model, settings); });  // the caller names the input
}

}  // namespace shardkit::fracture
