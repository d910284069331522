// GLSL 4.50 sources for render's passes, and a helper that compiles and links them.
#pragma once

#include <string>
#include <vector>

#include "shardkit/result.h"

namespace shardkit::render {

inline constexpr int kMaxLights = 16;  // lights beyond this are ignored

extern const char* const kSurfaceVertex;     // parts: world position, normal, uv, id (no #version)
extern const char* const kSurfaceMaterial;   // a part's surface and material, shared by the next two (no #version)
extern const char* const kGeometryFragment;  // parts into the G-buffer (no lighting, no #version)
extern const char* const kShadowVertex;     // parts into the key light's depth map
extern const char* const kShadowFragment;
extern const char* const kParticleVertex;   // camera-facing billboards, one instance each
extern const char* const kParticleFragment;
extern const char* const kParticleVectorFragment;  // particles' motion into the Vector AOV
extern const char* const kTileVertex;        // screen tiles in clip coordinates
extern const char* const kShadingCommon;     // G-buffer access and the id vote (no #version)
extern const char* const kBackgroundFragment;  // the frame targets' background (with VECTORS)
extern const char* const kLightingCommon;    // lights, shadow map, BRDF: shade_surface() (no #version)
extern const char* const kLightingFragment;  // G-buffer -> lit, resolved colour, id, normal + Z, depth, vectors
extern const char* const kForwardFragment;   // one sample: parts lit as drawn, into the frame targets
extern const char* const kMotionVectors;     // the Vector AOV's arithmetic (with VECTORS)

// A linked program's GL name, or an Internal error with the first line of the log.
Result<unsigned> build_program(const char* vertex, const char* fragment, const std::string& name);
// The geometry pass's program, with or without the base colour texture, into the
// compact (RG32UI) or the wide (RGBA32UI) G-buffer (see kGeometryFragment).
Result<unsigned> build_geometry_program(bool textured, bool compact);

// The frame targets' background, for the rectangle the forward pass or the shading
// passes draw in (vectors: attachment 3 too).
Result<unsigned> build_background_program(bool vectors);
// The shading pass's program for a G-buffer of `samples` samples per pixel (compact or
// wide, as build_geometry_program's), made for
// one set of lights: their kinds (0 directional, 1 point, 2 spot) in order, and the
// index of the one with the shadow map (-1 for none). vectors: it also writes the
// Vector AOV (frame attachment 3).
Result<unsigned> build_lighting_program(int samples, bool compact, bool vectors, const std::vector<int>& light_kinds,
                                        int shadow_light);
// The forward pass's program (one sample a pixel), for the same lights; vectors as
// build_lighting_program's.
Result<unsigned> build_forward_program(bool textured, bool vectors, const std::vector<int>& light_kinds,
                                       int shadow_light);

}  // namespace shardkit::render
