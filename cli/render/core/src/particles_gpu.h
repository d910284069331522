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
  float vector[4];  // screen motion in pixels (FrameImage::motion), when asked for
};

// What the particles' motion vectors are measured with: the camera's (y-up) world
// to clip transforms at the previous frame, this one and the next, and the image size.
struct ParticleMotion {
  Mat4 previous = identity_mat4(), now = identity_mat4(), next = identity_mat4();  // y-up world to clip
  int width = 1, height = 1;
};

// The particles at `time` (frames) in draw order (farthest first along `forward`).
// At a whole frame they are that frame's snapshot; between frames each particle
// moves linearly to where the same id is at the next frame (along its velocity when
// it is gone there), keeping its colour, size and alpha. With `motion`, each gets
// its vector to the previous and next frames' positions of its id (along its
// velocity where there is no such frame or id); otherwise the vector is 0.
std::vector<ParticleInstance> sorted_particles(const Track& track, double time, Vec3 eye, Vec3 forward,
                                               const ParticleMotion* motion = nullptr);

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
