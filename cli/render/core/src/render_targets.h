// The framebuffers of one Renderer.
//
// The parts are drawn into the G-buffer (multisampled when samples > 1), with no
// lighting, 16 bytes a sample (what the geometry pass costs grows with them), or 8
// where no material is textured (compact_gbuffer):
//   attachment 0: the surface packed in RGBA32UI (sqrt(base colour), octahedral
//          normal, roughness and metallic, id = part index + 1; see kGeometryFragment),
//          or in RG32UI (octahedral normal; material index and id)
//   depth: DEPTH_COMPONENT32F, reversed (1 at the near plane, 0 at the far one), which
//          gives float depth a relative precision of 1e-7 at every distance: the
//          shading passes compute Z and world positions from it.
// The shading passes light and resolve it into the single-sample frame,
// where the particles are then blended and from which the AOVs are read back:
//   attachment 0: colour, RGBA32F, linear premultiplied (float: read back as it is)
//   attachment 1: normal + Z, RGBA32F (0 and +inf for background)
//   attachment 2: id, R32UI (part index + 1, 0 for background)
//   attachment 3, only with vectors: the Vector AOV, RGBA32F
//   depth: DEPTH_COMPONENT32F, the reversed depth of the sample that gave id (particles
//          test it); at one sample the G-buffer's depth itself (frame_shares_depth),
//          which the shading passes test against without writing
// None of them is cleared: a background pass and the lighting (or the background pass
// and the forward pass) write every pixel of the rectangle anything is drawn in.
// Plus the key light's shadow map (DEPTH_COMPONENT32F, compare mode for PCF).
#pragma once

#include <vector>

#include "shardkit/result.h"

namespace shardkit::render {

inline constexpr int kShadowMapSize = 1024;
inline constexpr int kMaxSamples = 32;  // the shading shader's array sizes

struct RenderTargets {
  RenderTargets() = default;
  ~RenderTargets();
  RenderTargets(const RenderTargets&) = delete;
  RenderTargets& operator=(const RenderTargets&) = delete;

  // Needs a current context; samples is what was asked, samples_used what GL gave.
  Status create(int width, int height, int samples, bool vectors, bool compact_gbuffer);

  int width = 0, height = 0, samples_used = 1;
  bool vectors = false;                   // the frame has attachment 3
  bool compact_gbuffer = false;           // the G-buffer's surface is RG32UI (see above)
  bool frame_shares_depth = false;        // one sample: the frame's depth is gbuffer[1] (see above)
  std::vector<int> sample_order;          // sample indices, nearest the pixel centre first (vote ties)
  std::vector<float> sample_positions;    // x, y in the pixel per sample index
  unsigned gbuffer_fbo = 0, frame_fbo = 0;
  unsigned gbuffer[2] = {};               // the packed surface (see kGeometryFragment), depth
  unsigned shadow_fbo = 0, shadow_map = 0;

 private:
  Status create_frame(bool gbuffer_depth);
  Status create_gbuffer(int samples);
  Status create_shadow();
  unsigned textures_[12] = {};
  int texture_count_ = 0;
  unsigned new_texture(unsigned target);
};

}  // namespace shardkit::render
