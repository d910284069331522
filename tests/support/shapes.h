// Procedural test shapes, built in code so the core suite needs no files. Every
// shape is closed, consistently oriented (outward), and has exact analytic facts.
#pragma once

#include <array>
#include <vector>

#include "shardkit/model.h"

namespace shardkit::test {

Mesh cube_mesh(Vec3 lo, Vec3 hi);
Mesh uv_sphere_mesh(Vec3 centre, double radius, int stacks, int slices);
Mesh torus_mesh(double major_radius, double minor_radius, int major_segments, int minor_segments);
// An outer sphere and an inside-out inner sphere: a hollow ball with a void.
Mesh hollow_sphere_mesh(double outer_radius, double inner_radius, int stacks, int slices);
// The union of unit cells (i, j, k) scaled by `cell`: only exposed faces, two
// triangles each, on an exact lattice. Cells must not touch along edges only.
Mesh voxel_mesh(const std::vector<std::array<int, 3>>& cells, double cell);
// A U in the x-z plane: arms at x in [0,1] and [2,3], z in [0,3], joined by a base
// z in [0,1]; depth 1 along y. Volume 7.
Mesh u_shape_mesh();

Mesh transformed(Mesh mesh, double scale, Vec3 offset);
Mesh merged(const Mesh& a, const Mesh& b);
Model as_model(Mesh mesh, const std::string& name = "shape");

}  // namespace shardkit::test
