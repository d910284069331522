#include "render_targets.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace shardkit::render {
namespace {

constexpr GLenum kDrawBuffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2,
                                   GL_COLOR_ATTACHMENT3};

Status check_complete(GLuint fbo, const char* what) {
  const GLenum status = glCheckNamedFramebufferStatus(fbo, GL_FRAMEBUFFER);
  if (status == GL_FRAMEBUFFER_COMPLETE) return {};
  return internal_error(std::string("OpenGL: the ") + what + " framebuffer is incomplete (status " +
                        std::to_string(status) + ")");
}

struct SamplePattern {
  std::vector<int> order;         // nearest the pixel centre first, index order on ties
  std::vector<float> positions;   // x, y per sample index
};

// llvmpipe's 4x pattern is symmetric, so its order stays 0, 1, 2, 3.
SamplePattern sample_pattern(GLuint fbo, int samples) {
  SamplePattern pattern;
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  // Distances rounded so that symmetric positions tie exactly.
  std::vector<std::pair<long, int>> by_distance;
  for (int i = 0; i < samples; ++i) {
    GLfloat pos[2] = {0.5f, 0.5f};
    if (samples > 1) glGetMultisamplefv(GL_SAMPLE_POSITION, GLuint(i), pos);
    pattern.positions.insert(pattern.positions.end(), {pos[0], pos[1]});
    by_distance.push_back({std::lround(std::hypot(pos[0] - 0.5, pos[1] - 0.5) * 1e4), i});
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  std::sort(by_distance.begin(), by_distance.end());
  for (const auto& entry : by_distance) pattern.order.push_back(entry.second);
  return pattern;
}

}  // namespace

RenderTargets::~RenderTargets() {
  glDeleteTextures(texture_count_, textures_);
  const GLuint fbos[] = {frame_fbo, shadow_fbo, gbuffer_fbo};
  glDeleteFramebuffers(3, fbos);
}

unsigned RenderTargets::new_texture(unsigned target) {
  GLuint t = 0;
  glCreateTextures(target, 1, &t);
  textures_[texture_count_++] = t;
  return t;
}

Status RenderTargets::create_frame(bool gbuffer_depth) {
  glCreateFramebuffers(1, &frame_fbo);
  const GLenum formats[] = {GL_RGBA32F, GL_RGBA32F, GL_R32UI};
  for (int i = 0; i < 3; ++i) {
    GLuint t = new_texture(GL_TEXTURE_2D);
    glTextureStorage2D(t, 1, formats[i], width, height);
    glNamedFramebufferTexture(frame_fbo, GL_COLOR_ATTACHMENT0 + i, t, 0);
  }
  GLuint depth = gbuffer[1];
  if (!gbuffer_depth) {
    depth = new_texture(GL_TEXTURE_2D);
    glTextureStorage2D(depth, 1, GL_DEPTH_COMPONENT32F, width, height);
  }
  glNamedFramebufferTexture(frame_fbo, GL_DEPTH_ATTACHMENT, depth, 0);
  if (vectors) {
    GLuint t = new_texture(GL_TEXTURE_2D);
    glTextureStorage2D(t, 1, GL_RGBA32F, width, height);
    glNamedFramebufferTexture(frame_fbo, GL_COLOR_ATTACHMENT3, t, 0);
  }
  glNamedFramebufferDrawBuffers(frame_fbo, vectors ? 4 : 3, kDrawBuffers);
  return check_complete(frame_fbo, "frame");
}

Status RenderTargets::create_gbuffer(int samples) {
  glCreateFramebuffers(1, &gbuffer_fbo);
  const GLenum formats[] = {compact_gbuffer ? GLenum(GL_RG32UI) : GLenum(GL_RGBA32UI), GL_DEPTH_COMPONENT32F};
  for (int i = 0; i < 2; ++i) {
    GLuint t = new_texture(samples > 1 ? GL_TEXTURE_2D_MULTISAMPLE : GL_TEXTURE_2D);
    if (samples > 1) glTextureStorage2DMultisample(t, samples, formats[i], width, height, GL_TRUE);
    else glTextureStorage2D(t, 1, formats[i], width, height);
    if (samples <= 1) {
      // An integer texture with the default LINEAR filter is incomplete, and
      // texelFetch then reads 0.
      glTextureParameteri(t, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTextureParameteri(t, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    gbuffer[i] = t;
    glNamedFramebufferTexture(gbuffer_fbo, i == 0 ? GL_COLOR_ATTACHMENT0 : GL_DEPTH_ATTACHMENT, t, 0);
  }
  glNamedFramebufferDrawBuffers(gbuffer_fbo, 1, kDrawBuffers);
  if (Status s = check_complete(gbuffer_fbo, samples > 1 ? "multisampled G-buffer" : "G-buffer"); !s) return s;
  GLint used = 1;
  if (samples > 1) glGetTextureLevelParameteriv(gbuffer[0], 0, GL_TEXTURE_SAMPLES, &used);
  samples_used = std::max(used, 1);
  if (samples_used > kMaxSamples) return input_error("at most 32 samples");
  SamplePattern pattern = sample_pattern(gbuffer_fbo, samples_used);
  sample_order = std::move(pattern.order);
  sample_positions = std::move(pattern.positions);
  return {};
}

Status RenderTargets::create_shadow() {
  glCreateFramebuffers(1, &shadow_fbo);
  shadow_map = new_texture(GL_TEXTURE_2D);
  glTextureStorage2D(shadow_map, 1, GL_DEPTH_COMPONENT32F, kShadowMapSize, kShadowMapSize);
  glTextureParameteri(shadow_map, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(shadow_map, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  // Outside the map counts as lit: clamp to a border at the far plane.
  glTextureParameteri(shadow_map, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  glTextureParameteri(shadow_map, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
  const GLfloat border[] = {1, 1, 1, 1};
  glTextureParameterfv(shadow_map, GL_TEXTURE_BORDER_COLOR, border);
  glTextureParameteri(shadow_map, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTextureParameteri(shadow_map, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glNamedFramebufferTexture(shadow_fbo, GL_DEPTH_ATTACHMENT, shadow_map, 0);
  glNamedFramebufferDrawBuffer(shadow_fbo, GL_NONE);
  glNamedFramebufferReadBuffer(shadow_fbo, GL_NONE);
  return check_complete(shadow_fbo, "shadow");
}

Status RenderTargets::create(int w, int h, int samples, bool with_vectors, bool compact) {
  width = w;
  height = h;
  vectors = with_vectors;
  compact_gbuffer = compact;
  if (Status s = create_gbuffer(samples); !s) return s;
  frame_shares_depth = samples <= 1;
  if (Status s = create_frame(frame_shares_depth); !s) return s;
  return create_shadow();
}

}  // namespace shardkit::render
