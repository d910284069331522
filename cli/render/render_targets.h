// The framebuffers of one Renderer. With samples > 1 the parts are drawn into a
// multisampled framebuffer and resolved by a shader pass into the single-sample
// one; with samples = 1 they are drawn into the single-sample one directly.
//   attachment 0: colour, RGBA16F, linear premultiplied
//   attachment 1: normal + Z, RGBA32F (xyz world normal, w distance to the eye)
//   attachment 2: id, R32UI (part index + 1)
//   depth: DEPTH_COMPONENT32F
// Plus the key light's shadow map (DEPTH_COMPONENT32F, compare mode for PCF).
#pragma once

#include <vector>

#include "shardkit/result.h"

namespace shardkit::render {

inline constexpr int kShadowMapSize = 2048;
inline constexpr int kMaxResolveSamples = 32;  // the resolve shader's array size

struct RenderTargets {
  RenderTargets() = default;
  ~RenderTargets();
  RenderTargets(const RenderTargets&) = delete;
  RenderTargets& operator=(const RenderTargets&) = delete;

  // Needs a current context; samples is what was asked, samples_used what GL gave.
  Status create(int width, int height, int samples);

  int width = 0, height = 0, samples_used = 1;
  std::vector<int> sample_order;  // sample indices, nearest the pixel centre first (resolve ties)
  unsigned draw_fbo = 0;          // where the parts are drawn (the MSAA one or `resolved_fbo`)
  unsigned resolved_fbo = 0;      // single sample, read back
  unsigned shadow_fbo = 0, shadow_map = 0;
  unsigned msaa_color = 0, msaa_normal_z = 0, msaa_id = 0;  // textures, 0 without MSAA

 private:
  Status create_resolved();
  Status create_msaa(int samples);
  Status create_shadow();
  unsigned textures_[10] = {};
  int texture_count_ = 0;
  unsigned new_texture(unsigned target);
};

}  // namespace shardkit::render
