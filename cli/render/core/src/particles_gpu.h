// Particle groups as camera-facing soft billboards. Per frame the live particles of
// every group are sorted back to front by view depth on the CPU (a stable sort, so
// equal depths keep group-then-particle order and frames stay deterministic) and
// streamed as one instanced draw. Drawn after the opaque parts with depth test on,
// depth write off and premultiplied blending (ONE, ONE_MINUS_SRC_ALPHA).
#pragma once

#include <vector>

#include "shardkit/track.h"
#include "shardkit/vec.h"

namespace shardkit::render {

struct ParticleInstance {
  float centre[3];
  float size;  // the billboard's side in world units
  float color[3];
  float alpha;
};

// The particles of `frame` in draw order (farthest first along `forward`).
std::vector<ParticleInstance> sorted_particles(const Track& track, int frame, Vec3 eye, Vec3 forward);

class ParticlesGpu {
 public:
  ParticlesGpu() = default;
  ~ParticlesGpu();
  ParticlesGpu(const ParticlesGpu&) = delete;
  ParticlesGpu& operator=(const ParticlesGpu&) = delete;

  void create();  // needs a current GL context
  // Uploads and draws; the caller has bound the program and set blend/depth state.
  void draw(const std::vector<ParticleInstance>& particles);

 private:
  unsigned vao_ = 0, buffer_ = 0;
  std::size_t capacity_ = 0;  // instances the buffer holds
};

}  // namespace shardkit::render
