// The shadow map's casters at the map's own resolution. A depth map of 1024 texels
// across cannot tell a 236,288-triangle torus from one with a tenth of the triangles
// when no vertex moves by more than a fraction of a texel, and llvmpipe's cost for
// the shadow pass goes with its triangles (set-up, binning and the 4x4 blocks each
// one touches). So each part casts a simplified copy of itself: same vertices, fewer
// triangles, never further than a tolerance from the surface it stands for.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace shardkit::render {

// `triangles` (three indices a triangle into `positions`, x y z floats a vertex)
// simplified by edge collapse while the error stays within `tolerance`, in the
// positions' units (meshoptimizer's simplifier: Garland and Heckbert, "Surface
// Simplification Using Quadric Error Metrics", SIGGRAPH 1997). The error is a
// quadric's root, not a distance bound: on tori the surface moved by up to 2.6 times
// the tolerance (tests/render/shadow_casters_test.cpp). Vertices at the same
// position count as one, so seams where normals or uvs split a vertex neither open
// nor stop the collapse; a closed surface stays closed. Returns indices into the
// same vertices (a subset of them); `triangles` unchanged when tolerance <= 0.
std::vector<std::uint32_t> simplified_casters(std::span<const float> positions,
                                              std::span<const std::uint32_t> triangles, float tolerance);

}  // namespace shardkit::render
