// Plane fracture: cut a Model by planes in general form, close every cut with a
// triangulated cap, split each side into its connected solids and compute the
// mass properties of every part.
#pragma once

#include <array>
#include <functional>
#include <map>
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

struct FractureSettings {
  std::vector<Plane> planes;                     // applied in order, each to every part it crosses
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
  std::vector<std::string> warnings;
  std::vector<std::pair<std::string, double>> timings_ms;  // phase -> milliseconds, in phase order
};

// Never throws. Input errors (no triangles, non-finite coordinates, a plane with
// A=B=C=0) come back as ErrorKind::Input.
Result<FractureOutput> fracture_model(const Model& model, const FractureSettings& settings);

}  // namespace shardkit::fracture
