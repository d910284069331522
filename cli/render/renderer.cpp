#include "renderer.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <unordered_map>

#include "particles_gpu.h"
#include "render_targets.h"
#include "scene_gpu.h"
#include "shaders.h"

namespace shardkit::render {
namespace {

struct Programs {
  GLuint surface = 0, shadow = 0, particles = 0, resolve = 0;
  GLuint empty_vao = 0;  // core profile draws need a VAO even with no attributes
  ~Programs() {
    for (GLuint p : {surface, shadow, particles, resolve})
      if (p != 0) glDeleteProgram(p);
    if (empty_vao != 0) glDeleteVertexArrays(1, &empty_vao);
  }
};

// The lights of one frame, in the layout the surface shader's uniforms take.
struct LightSet {
  int count = 0;
  GLint kind[kMaxLights] = {};
  GLfloat position[kMaxLights * 3] = {}, direction[kMaxLights * 3] = {}, radiance[kMaxLights * 3] = {};
  GLfloat range[kMaxLights] = {}, cone[kMaxLights * 2] = {};
  int shadow = -1;  // index of the light with the shadow map
  Vec3 ambient;
  void add(SceneLight::Kind k, Vec3 pos, Vec3 dir, Vec3 rad, double rng, double inner, double outer);
};

void put3(GLfloat* out, Vec3 v) {
  out[0] = GLfloat(v.x);
  out[1] = GLfloat(v.y);
  out[2] = GLfloat(v.z);
}

void LightSet::add(SceneLight::Kind k, Vec3 pos, Vec3 dir, Vec3 rad, double rng, double inner, double outer) {
  if (count >= kMaxLights) return;
  const int i = count++;
  kind[i] = k == SceneLight::Kind::Directional ? 0 : (k == SceneLight::Kind::Point ? 1 : 2);
  put3(position + 3 * i, pos);
  put3(direction + 3 * i, normalized(dir));
  put3(radiance + 3 * i, rad);
  range[i] = GLfloat(std::max(rng, 0.0));
  // KHR_lights_punctual's cone attenuation as a scale and an offset of cos(angle).
  const double scale = 1.0 / std::max(0.001, std::cos(inner) - std::cos(outer));
  cone[2 * i] = GLfloat(scale);
  cone[2 * i + 1] = GLfloat(-std::cos(outer) * scale);
  if (shadow < 0 && kind[i] == 0) shadow = i;
}

struct CameraBasis {
  Vec3 forward, right, up;
};

CameraBasis basis(const Camera& camera) {
  const Vec3 f = normalized(camera.target - camera.eye);
  const Vec3 r = normalized(cross(f, safe_up(f, camera.up)));
  return {f, r, cross(r, f)};
}

// Without scene lights: a key light from above and in front, to the camera's left
// (shadowed), a weaker fill from the right, and a little ambient. They follow the
// camera so that any view is lit from the front.
LightSet default_lights(const Camera& camera) {
  const CameraBasis b = basis(camera);
  LightSet set;
  const Vec3 key = normalized(b.right * -0.45 + b.up * 0.85 - b.forward * 0.6);
  const Vec3 fill = normalized(b.right * 0.8 + b.up * 0.1 - b.forward * 0.5);
  set.add(SceneLight::Kind::Directional, {}, -key, {2.6, 2.6, 2.6}, 0, 0, 0.78);
  set.add(SceneLight::Kind::Directional, {}, -fill, {0.7, 0.7, 0.75}, 0, 0, 0.78);
  set.shadow = 0;
  set.ambient = {0.06, 0.06, 0.065};
  return set;
}

LightSet scene_lights(const std::vector<SceneLight>& lights) {
  LightSet set;
  for (const SceneLight& l : lights)
    set.add(l.kind, l.position, l.direction, l.color * l.intensity, l.range, l.inner_cone, l.outer_cone);
  return set;
}

std::array<float, 16> to_float(const Mat4& m) {
  std::array<float, 16> f{};
  for (int i = 0; i < 16; ++i) f[i] = float(m[i]);
  return f;
}

GLint loc(GLuint program, const char* name) { return glGetUniformLocation(program, name); }

void set_matrix(GLuint program, const char* name, const Mat4& m) {
  const std::array<float, 16> f = to_float(m);
  glProgramUniformMatrix4fv(program, loc(program, name), 1, GL_FALSE, f.data());
}

void set_vec3(GLuint program, const char* name, Vec3 v) {
  glProgramUniform3f(program, loc(program, name), float(v.x), float(v.y), float(v.z));
}

Status validate_camera(const Camera& c) {
  const bool ok = is_finite(c.eye) && is_finite(c.target) && length(c.target - c.eye) > 0 && c.yfov > 0 &&
                  c.yfov < 3.14 && c.znear > 0 && (c.zfar <= 0 || c.zfar > c.znear);
  if (ok) return {};
  return input_error("bad camera (needs eye != target, 0 < yfov < pi, 0 < znear < zfar)");
}

void flip_rows(std::vector<float>& data, int width, int height, int channels) {
  const std::size_t row = std::size_t(width) * channels;
  for (int y = 0; y < height / 2; ++y)
    std::swap_ranges(data.begin() + y * row, data.begin() + (y + 1) * row, data.begin() + (height - 1 - y) * row);
}

}  // namespace

// Everything a Renderer owns. Members are destroyed in reverse order: the GL
// objects before the context.
struct Renderer::State {
  RenderSettings settings;
  std::unique_ptr<GlContext> context;
  std::unique_ptr<RenderTargets> targets;
  std::unique_ptr<Programs> programs;
  std::unique_ptr<SceneGpu> scene;
  std::unique_ptr<ParticlesGpu> particles;
  // What load kept of the input: per part its piece track (or none) and rest pose.
  std::vector<int> piece_of_part;
  std::vector<Vec3> rest_translation;
  Track track;
  std::vector<SceneLight> lights;
  Sphere bounds;
  bool loaded = false;

  ~State() {
    if (context && !context->make_current()) return;  // leak rather than touch another context
    particles.reset();
    scene.reset();
    programs.reset();
    targets.reset();
  }
  Status init();
  std::vector<std::array<float, 16>> models(int frame) const;
  void shadow_pass(const LightSet& lights, Mat4& shadow_matrix);
  void surface_pass(const Camera& camera, const Mat4& view_projection, const LightSet& lights,
                    const Mat4& shadow_matrix);
  void particle_pass(int frame, const Camera& camera, const Mat4& view_projection);
  void clear_targets();
  void resolve_pass();
  FrameImage read_back() const;
  Result<FrameImage> render(int frame, const Camera& camera);
};

namespace {

Status check_settings(const RenderSettings& s) {
  if (s.width < 1 || s.height < 1 || s.width > 16384 || s.height > 16384)
    return input_error("image size must be 1..16384 pixels a side");
  if (s.samples < 1) return input_error("samples must be at least 1");
  return {};
}

int max_samples() {
  GLint color = 1, depth = 1, integer = 1;
  glGetIntegerv(GL_MAX_COLOR_TEXTURE_SAMPLES, &color);
  glGetIntegerv(GL_MAX_DEPTH_TEXTURE_SAMPLES, &depth);
  glGetIntegerv(GL_MAX_INTEGER_SAMPLES, &integer);
  return std::min({color, depth, integer});
}

Result<GLuint> program(const char* vs, const char* fs, const char* name) { return build_program(vs, fs, name); }

}  // namespace

Status Renderer::State::init() {
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
  if (settings.width > max_size || settings.height > max_size)
    return input_error("image size exceeds this GL's limit of " + std::to_string(max_size));
  if (settings.samples > 1 && settings.samples > max_samples())
    return input_error("" + std::to_string(settings.samples) + " samples not supported (at most " +
                       std::to_string(max_samples()) + ")");
  programs = std::make_unique<Programs>();
  struct Spec { GLuint* out; const char* vs; const char* fs; const char* name; };
  const Spec specs[] = {{&programs->surface, kSurfaceVertex, kSurfaceFragment, "surface"},
                        {&programs->shadow, kShadowVertex, kShadowFragment, "shadow"},
                        {&programs->particles, kParticleVertex, kParticleFragment, "particles"}};
  for (const Spec& s : specs) {
    Result<GLuint> p = program(s.vs, s.fs, s.name);
    if (!p) return p.error();
    *s.out = *p;
  }
  glCreateVertexArrays(1, &programs->empty_vao);
  targets = std::make_unique<RenderTargets>();
  if (Status s = targets->create(settings.width, settings.height, settings.samples); !s) return s;
  if (targets->samples_used > 1) {
    Result<GLuint> resolve = build_resolve_program(targets->samples_used);
    if (!resolve) return resolve.error();
    programs->resolve = *resolve;
  }
  particles = std::make_unique<ParticlesGpu>();
  particles->create();
  scene = std::make_unique<SceneGpu>();
  if (glGetError() != GL_NO_ERROR) return internal_error("OpenGL: setting up the renderer failed");
  return {};
}

std::vector<std::array<float, 16>> Renderer::State::models(int frame) const {
  std::vector<std::array<float, 16>> out(piece_of_part.size());
  for (std::size_t p = 0; p < piece_of_part.size(); ++p) {
    Vec3 t = rest_translation[p];
    Quat q;
    if (piece_of_part[p] >= 0) {
      const PieceTrack& piece = track.pieces[std::size_t(piece_of_part[p])];
      if (!piece.translation.empty()) t = piece.translation[std::min<std::size_t>(frame, piece.translation.size() - 1)];
      if (!piece.rotation.empty()) q = piece.rotation[std::min<std::size_t>(frame, piece.rotation.size() - 1)];
    }
    out[p] = to_float(rigid_transform(t, q));
  }
  return out;
}

// Orthographic depth map from the shadowed directional light, fitted to the whole
// animation's bounds so it does not swim from frame to frame.
void Renderer::State::shadow_pass(const LightSet& lights, Mat4& shadow_matrix) {
  const double r = bounds.radius;
  Vec3 d{lights.direction[3 * lights.shadow], lights.direction[3 * lights.shadow + 1],
         lights.direction[3 * lights.shadow + 2]};
  const Mat4 view = look_at(bounds.centre - d * (2 * r), bounds.centre, safe_up(d, {0, 1, 0}));
  const Mat4 view_projection = multiply(orthographic(-r, r, -r, r, r * 0.9, r * 3.1), view);
  const Mat4 to_unit{0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 0.5, 0, 0.5, 0.5, 0.5, 1};
  shadow_matrix = multiply(to_unit, view_projection);
  glBindFramebuffer(GL_FRAMEBUFFER, targets->shadow_fbo);
  glViewport(0, 0, kShadowMapSize, kShadowMapSize);
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.5f, 2.0f);
  glUseProgram(programs->shadow);
  set_matrix(programs->shadow, "u_view_projection", view_projection);
  scene->draw_all();
  glDisable(GL_POLYGON_OFFSET_FILL);
}

void Renderer::State::surface_pass(const Camera& camera, const Mat4& view_projection, const LightSet& lights,
                                   const Mat4& shadow_matrix) {
  const GLuint p = programs->surface;
  glUseProgram(p);
  set_matrix(p, "u_view_projection", view_projection);
  set_vec3(p, "u_eye", camera.eye);
  set_vec3(p, "u_ambient", lights.ambient);
  glProgramUniform1i(p, loc(p, "u_light_count"), lights.count);
  glProgramUniform1iv(p, loc(p, "u_light_kind"), kMaxLights, lights.kind);
  glProgramUniform3fv(p, loc(p, "u_light_position"), kMaxLights, lights.position);
  glProgramUniform3fv(p, loc(p, "u_light_direction"), kMaxLights, lights.direction);
  glProgramUniform3fv(p, loc(p, "u_light_radiance"), kMaxLights, lights.radiance);
  glProgramUniform1fv(p, loc(p, "u_light_range"), kMaxLights, lights.range);
  glProgramUniform2fv(p, loc(p, "u_light_cone"), kMaxLights, lights.cone);
  glProgramUniform1i(p, loc(p, "u_shadow_light"), lights.shadow);
  set_matrix(p, "u_shadow_matrix", shadow_matrix);
  glProgramUniform1f(p, loc(p, "u_shadow_texel"), 1.0f / kShadowMapSize);
  // About two shadow texels in world units: enough against acne at 2048^2.
  glProgramUniform1f(p, loc(p, "u_shadow_bias"), float(4.0 * bounds.radius / kShadowMapSize));
  glBindTextureUnit(1, targets->shadow_map);
  for (const GpuMaterial& m : scene->materials()) {
    if (m.index_count == 0) continue;
    if (m.double_sided) glDisable(GL_CULL_FACE); else glEnable(GL_CULL_FACE);
    glProgramUniform4fv(p, loc(p, "u_base_color"), 1, m.base_color.data());
    glProgramUniform1f(p, loc(p, "u_metallic"), m.metallic);
    glProgramUniform1f(p, loc(p, "u_roughness"), m.roughness);
    glProgramUniform1i(p, loc(p, "u_has_texture"), m.texture != 0);
    glBindTextureUnit(0, m.texture);
    scene->draw(m);
  }
  glDisable(GL_CULL_FACE);
}

void Renderer::State::particle_pass(int frame, const Camera& camera, const Mat4& view_projection) {
  const CameraBasis b = basis(camera);
  const std::vector<ParticleInstance> sorted = sorted_particles(track, frame, camera.eye, b.forward);
  if (sorted.empty()) return;
  const GLuint p = programs->particles;
  glUseProgram(p);
  set_matrix(p, "u_view_projection", view_projection);
  set_vec3(p, "u_right", b.right);
  set_vec3(p, "u_up", b.up);
  // Colour only: particles have no id, normal or Z, and never hide what is behind.
  glColorMaski(1, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glColorMaski(2, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glDepthMask(GL_FALSE);
  glEnablei(GL_BLEND, 0);
  glBlendFunci(0, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  particles->draw(sorted);
  glDisablei(GL_BLEND, 0);
  glDepthMask(GL_TRUE);
  glColorMaski(1, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glColorMaski(2, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

void Renderer::State::resolve_pass() {
  if (targets->samples_used <= 1) return;
  const GLuint p = programs->resolve;
  glBindFramebuffer(GL_FRAMEBUFFER, targets->resolved_fbo);
  glDisable(GL_DEPTH_TEST);
  glUseProgram(p);
  const std::vector<int>& order = targets->sample_order;
  glProgramUniform1iv(p, loc(p, "u_order"), GLsizei(order.size()), order.data());
  glBindTextureUnit(0, targets->msaa_color);
  glBindTextureUnit(1, targets->msaa_normal_z);
  glBindTextureUnit(2, targets->msaa_id);
  glBindVertexArray(programs->empty_vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

FrameImage Renderer::State::read_back() const {
  FrameImage image;
  const int w = targets->width, h = targets->height;
  const std::size_t n = std::size_t(w) * std::size_t(h);
  image.width = w;
  image.height = h;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, targets->resolved_fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  if (settings.color) {
    image.rgba.resize(n * 4);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, image.rgba.data());
    flip_rows(image.rgba, w, h, 4);
  }
  // id is always read: it marks the background for Z.
  std::vector<std::uint32_t> id(n);
  glReadBuffer(GL_COLOR_ATTACHMENT2);
  glReadPixels(0, 0, w, h, GL_RED_INTEGER, GL_UNSIGNED_INT, id.data());
  for (int y = 0; y < h / 2; ++y)
    std::swap_ranges(id.begin() + std::size_t(y) * w, id.begin() + std::size_t(y + 1) * w,
                     id.begin() + std::size_t(h - 1 - y) * w);
  if (settings.depth || settings.normal) {
    std::vector<float> nz(n * 4);
    glReadBuffer(GL_COLOR_ATTACHMENT1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, nz.data());
    flip_rows(nz, w, h, 4);
    if (settings.depth) image.depth.resize(n);
    if (settings.normal) image.normal.resize(n * 3);
    for (std::size_t i = 0; i < n; ++i) {
      const bool hit = id[i] != 0;
      if (settings.depth) image.depth[i] = hit ? nz[i * 4 + 3] : std::numeric_limits<float>::infinity();
      if (settings.normal)
        for (int c = 0; c < 3; ++c) image.normal[i * 3 + c] = hit ? nz[i * 4 + c] : 0.0f;
    }
  }
  if (settings.id) image.id = std::move(id);
  return image;
}

// Background colour premultiplied, id 0, depth 1.
void Renderer::State::clear_targets() {
  glBindFramebuffer(GL_FRAMEBUFFER, targets->draw_fbo);
  glViewport(0, 0, settings.width, settings.height);
  const auto& bg = settings.background;
  const GLfloat clear_color[] = {GLfloat(bg[0] * bg[3]), GLfloat(bg[1] * bg[3]), GLfloat(bg[2] * bg[3]), GLfloat(bg[3])};
  const GLuint zero_id[] = {0, 0, 0, 0};
  const GLfloat far_depth = 1.0f;
  glClearNamedFramebufferfv(targets->draw_fbo, GL_COLOR, 0, clear_color);
  // Normal + Z is not cleared: it is read only where a part was drawn (id != 0).
  glClearNamedFramebufferuiv(targets->draw_fbo, GL_COLOR, 2, zero_id);
  glClearNamedFramebufferfv(targets->draw_fbo, GL_DEPTH, 0, &far_depth);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
}

Result<FrameImage> Renderer::State::render(int frame, const Camera& camera) {
  if (!loaded) return internal_error("render() called before load()");
  const int frames = std::max(track.frames, 1);
  if (frame < 0 || frame >= frames)
    return input_error("frame " + std::to_string(frame) + " is outside 0.." + std::to_string(frames - 1));
  if (Status s = validate_camera(camera); !s) return s.error();
  if (Status s = context->make_current(); !s) return s.error();
  const double aspect = double(settings.width) / settings.height;
  const Mat4 view = view_matrix(camera);
  const Mat4 view_projection = multiply(projection_matrix(camera, aspect), view);
  scene->set_models(models(frame));
  scene->bind();
  const LightSet lights = this->lights.empty() ? default_lights(camera) : scene_lights(this->lights);
  Mat4 shadow_matrix = identity_mat4();
  if (lights.shadow >= 0 && scene->triangle_count() > 0) shadow_pass(lights, shadow_matrix);

  clear_targets();
  scene->bind();
  surface_pass(camera, view_projection, lights, shadow_matrix);
  particle_pass(frame, camera, view_projection);
  resolve_pass();
  FrameImage image = read_back();
  if (glGetError() != GL_NO_ERROR) return internal_error("OpenGL: drawing frame " + std::to_string(frame) + " failed");
  image.frame = frame;
  image.world_to_camera = row_major(view);
  image.world_to_ndc = row_major(view_projection);
  return image;
}

Renderer::Renderer(std::unique_ptr<State> state) : state_(std::move(state)) {}
Renderer::~Renderer() = default;

Result<std::unique_ptr<Renderer>> Renderer::create(const RenderSettings& settings) {
  try {
    if (Status s = check_settings(settings); !s) return s.error();
    auto state = std::make_unique<State>();
    state->settings = settings;
    Result<std::unique_ptr<GlContext>> context = GlContext::create(settings.device);
    if (!context) return context.error();
    state->context = std::move(*context);
    if (Status s = state->init(); !s) return s.error();
    return std::unique_ptr<Renderer>(new Renderer(std::move(state)));
  } catch (const std::exception& e) {
    return internal_error(std::string("internal error: ") + e.what());
  }
}

Status Renderer::load(const RenderInput& input, const std::vector<DecodedImage>& textures) {
  try {
    State& s = *state_;
    if (Status c = s.context->make_current(); !c) return c;
    s.loaded = false;
    if (Status u = s.scene->upload(input.scene, textures); !u) return u;
    s.piece_of_part.assign(input.scene.parts.size(), -1);
    s.rest_translation.clear();
    std::unordered_map<std::string, int> piece_by_name;
    for (std::size_t k = 0; k < input.track.pieces.size(); ++k)
      piece_by_name.try_emplace(input.track.pieces[k].node, int(k));  // the first of a name wins
    for (std::size_t p = 0; p < input.scene.parts.size(); ++p) {
      const Part& part = input.scene.parts[p];
      s.rest_translation.push_back(part.centre_of_mass);
      if (auto it = piece_by_name.find(part.name); it != piece_by_name.end()) s.piece_of_part[p] = it->second;
    }
    s.track = input.track;
    s.lights = input.lights;
    s.bounds = animation_bounds(input);
    s.loaded = true;
    return {};
  } catch (const std::exception& e) {
    return internal_error(std::string("internal error: ") + e.what());
  }
}

Result<FrameImage> Renderer::render(int frame, const Camera& camera) {
  try {
    return state_->render(frame, camera);
  } catch (const std::exception& e) {
    return internal_error(std::string("internal error: ") + e.what());
  }
}

const std::vector<std::string>& Renderer::warnings() const { return state_->scene->warnings(); }
const std::string& Renderer::device_description() const { return state_->context->description(); }
int Renderer::samples() const { return state_->targets->samples_used; }

}  // namespace shardkit::render
