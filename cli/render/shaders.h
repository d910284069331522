// GLSL 4.50 sources for render's passes, and a helper that compiles and links them.
#pragma once

#include <string>

#include "shardkit/result.h"

namespace shardkit::render {

inline constexpr int kMaxLights = 16;  // lights beyond this are ignored

extern const char* const kSurfaceVertex;    // parts: world position, normal, uv, id
extern const char* const kSurfaceFragment;  // metallic-roughness shading + AOVs
extern const char* const kShadowVertex;     // parts into the key light's depth map
extern const char* const kShadowFragment;
extern const char* const kParticleVertex;   // camera-facing billboards, one instance each
extern const char* const kParticleFragment;
extern const char* const kResolveVertex;    // full-screen triangle
extern const char* const kResolveFragment;  // MSAA resolve of colour, normal+Z and id (no #version)

// A linked program's GL name, or an Internal error with the first line of the log.
Result<unsigned> build_program(const char* vertex, const char* fragment, const std::string& name);
// The resolve program for `samples` samples per pixel.
Result<unsigned> build_resolve_program(int samples);

}  // namespace shardkit::render
