// Fracture: cut a Model by planes in general form, into Voronoi cells, or by a
// jittered grid of slices; close every cut with a triangulated cap, split each
// piece into its connected solids and compute the mass properties of every part.
#pragma once

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "shardkit/model.h"
#include "shardkit/result.h"

namespace shardkit::fracture {

// A*x + B*y + C*z + D = 0 in the input's world units. The positive side is where
// the left-hand side is > 0.
struct Plane {
  double a = 0, b = 0, c = 0, d = 0;
};

// Voronoi seeds clustered around an impact: small pieces near it, large ones far away.
struct Impact {
  Vec3 centre;
  double radius = 0;  // world units; a share of the seeds falls inside this sphere
};

// A grid of slices through the input's bounding box, each plane tilted and shifted
// at random (bricks, planks, tiles).
struct SliceGrid {
  std::array<unsigned, 3> counts{1, 1, 1};  // pieces along x, y, z (1 = no cut on that axis)
  double jitter_degrees = 0;                // largest tilt of a plane
  double jitter_offset = 0;                 // largest shift, as a fraction of the slice spacing
};

struct FractureSettings {
  // The pattern: planes (the default), Voronoi cells from voronoi_count random seeds
  // or from seed_points, or slices. Only one of voronoi_count, seed_points, slices.
  std::vector<Plane> planes;                     // applied in order, each to every part it crosses
  std::size_t voronoi_count = 0;                 // seeds uniform in the volume
  std::vector<Vec3> seed_points;                 // seeds given (outside ones are kept)
  std::optional<Impact> impact;                  // with voronoi_count
  std::optional<SliceGrid> slices;
  std::uint64_t seed = 0;                        // for random seeds and jitter
  // Levels 2, 3, ...: each closed leaf of the level before is broken into this many
  // Voronoi cells (seeds in its own volume). The parts form a tree (Part::parent).
  std::vector<std::size_t> level_counts;
  double density = 1.0;                          // mass per world unit^3
  std::string interior_material_name = "interior";
  std::array<double, 3> interior_color{0.8, 0.35, 0.25};  // linear RGB of the caps
  double cap_uv_scale = 1.0;                     // UV units per world unit on caps
  // More parts than this is an input error, reported as soon as the input's solids or
  // a plane's cut exceed it, before the work that would follow (docs/robustness.md).
  std::size_t max_parts = 100000;
  unsigned threads = 0;                          // 0: every hardware thread. Output is the same.
  // Called after each part is cut: (work done, total), for a progress display.
  std::function<void(std::size_t, std::size_t)> on_progress;
};

// Facts about the input mesh after welding.
struct InputDiagnostics {
  std::size_t input_triangles = 0;
  std::size_t welded_vertices = 0;           // duplicate positions merged
  std::size_t unreferenced_vertices = 0;     // dropped
  std::size_t degenerate_triangles = 0;      // repeated vertex after welding: dropped
  std::size_t open_boundary_edges = 0;       // edges used by one triangle
  std::size_t non_manifold_edges = 0;        // edges used by more than two, or twice the same way
  std::size_t reoriented_shells = 0;         // inside-out closed shells that were flipped
  bool closed = false;
  double volume = 0;                         // signed volume after reorientation
  double area = 0;
  Vec3 bbox_min, bbox_max;                   // of the positions triangles use (world units)
  // The solid's centre of mass (uniform density): the parts' centres weighted by their
  // volumes, which for a closed input is the input's own. Zero when the input is open
  // or has no volume (has_centre_of_mass false).
  Vec3 centre_of_mass;
  bool has_centre_of_mass = false;
};

struct FractureOutput {
  PartsScene scene;
  InputDiagnostics input;
  double part_volume_sum = 0;
  double volume_error = 0;                   // |sum - input| / |input| (0 for zero volume)
  std::size_t open_cut_chains = 0;           // cut chains that did not close (open inputs): not capped
  // Cells: the seeds used, how many lay outside the mesh, how many repeats were dropped.
  std::size_t seeds = 0, seeds_outside = 0, duplicate_seeds = 0;
  std::vector<Plane> planes_used;            // the planes cut by (plane and slice modes)
  std::vector<std::string> warnings;
  std::vector<std::pair<std::string, double>> timings_ms;  // phase -> milliseconds, in phase order
};

// Never throws. Input errors (no triangles, non-finite coordinates, a plane with
// A=B=C=0) come back as ErrorKind::Input.
Result<FractureOutput> fracture_model(const Model& model, const FractureSettings& settings);

}  // namespace shardkit::fracture
