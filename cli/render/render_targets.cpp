#include "render_targets.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace shardkit::render {
namespace {

constexpr GLenum kDrawBuffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};

Status check_complete(GLuint fbo, const char* what) {
  const GLenum status = glCheckNamedFramebufferStatus(fbo, GL_FRAMEBUFFER);
  if (status == GL_FRAMEBUFFER_COMPLETE) return {};
  return internal_error(std::string("OpenGL: the ") + what + " framebuffer is incomplete (status " +
                        std::to_string(status) + ")");
}

// Sample indices by distance from the pixel centre, index order on ties (4x
// patterns are symmetric, so llvmpipe's 4x keeps 0, 1, 2, 3).
std::vector<int> centre_first(GLuint fbo, int samples) {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  // Distances rounded so that symmetric positions tie exactly.
  std::vector<std::pair<long, int>> by_distance;
  for (int i = 0; i < samples; ++i) {
    GLfloat pos[2] = {0.5f, 0.5f};
    glGetMultisamplefv(GL_SAMPLE_POSITION, GLuint(i), pos);
    by_distance.push_back({std::lround(std::hypot(pos[0] - 0.5, pos[1] - 0.5) * 1e4), i});
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  std::sort(by_distance.begin(), by_distance.end());
  std::vector<int> order;
  for (const auto& entry : by_distance) order.push_back(entry.second);
  return order;
}

}  // namespace

RenderTargets::~RenderTargets() {
  glDeleteTextures(texture_count_, textures_);
  const GLuint fbos[] = {resolved_fbo, shadow_fbo, draw_fbo != resolved_fbo ? draw_fbo : 0u};
  glDeleteFramebuffers(3, fbos);
}

unsigned RenderTargets::new_texture(unsigned target) {
  GLuint t = 0;
  glCreateTextures(target, 1, &t);
  textures_[texture_count_++] = t;
  return t;
}

Status RenderTargets::create_resolved() {
  glCreateFramebuffers(1, &resolved_fbo);
  const GLenum formats[] = {GL_RGBA16F, GL_RGBA32F, GL_R32UI};
  for (int i = 0; i < 3; ++i) {
    GLuint t = new_texture(GL_TEXTURE_2D);
    glTextureStorage2D(t, 1, formats[i], width, height);
    glNamedFramebufferTexture(resolved_fbo, GL_COLOR_ATTACHMENT0 + i, t, 0);
  }
  GLuint depth = new_texture(GL_TEXTURE_2D);
  glTextureStorage2D(depth, 1, GL_DEPTH_COMPONENT32F, width, height);
  glNamedFramebufferTexture(resolved_fbo, GL_DEPTH_ATTACHMENT, depth, 0);
  glNamedFramebufferDrawBuffers(resolved_fbo, 3, kDrawBuffers);
  return check_complete(resolved_fbo, "resolved");
}

Status RenderTargets::create_msaa(int samples) {
  glCreateFramebuffers(1, &draw_fbo);
  const GLenum formats[] = {GL_RGBA16F, GL_RGBA32F, GL_R32UI, GL_DEPTH_COMPONENT32F};
  unsigned* names[] = {&msaa_color, &msaa_normal_z, &msaa_id, nullptr};
  for (int i = 0; i < 4; ++i) {
    GLuint t = new_texture(GL_TEXTURE_2D_MULTISAMPLE);
    glTextureStorage2DMultisample(t, samples, formats[i], width, height, GL_TRUE);
    if (names[i] != nullptr) *names[i] = t;
    glNamedFramebufferTexture(draw_fbo, i < 3 ? GL_COLOR_ATTACHMENT0 + i : GL_DEPTH_ATTACHMENT, t, 0);
  }
  glNamedFramebufferDrawBuffers(draw_fbo, 3, kDrawBuffers);
  if (Status s = check_complete(draw_fbo, "multisampled"); !s) return s;
  GLint used = samples;
  glGetTextureLevelParameteriv(msaa_color, 0, GL_TEXTURE_SAMPLES, &used);
  samples_used = used;
  if (used > kMaxResolveSamples) return input_error("at most 32 samples");
  sample_order = centre_first(draw_fbo, used);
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

Status RenderTargets::create(int w, int h, int samples) {
  width = w;
  height = h;
  if (Status s = create_resolved(); !s) return s;
  if (Status s = create_shadow(); !s) return s;
  if (samples <= 1) {
    draw_fbo = resolved_fbo;
    samples_used = 1;
    return {};
  }
  return create_msaa(samples);
}

}  // namespace shardkit::render
