#include "shardkit/render/renderer.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <unordered_map>

#include "frame_motion.h"
#include "lights.h"
#include "particles_gpu.h"
#include "render_targets.h"
#include "scene_gpu.h"
#include "shaders.h"
#include "shardkit/guard.h"

namespace shardkit::render {
namespace {

// Shading::Automatic lights as it draws at one sample below this many triangles for
// each pixel of the image (see Renderer::State::forward).
constexpr double kForwardTrianglesPerPixel = 0.05;

struct Programs {
  GLuint geometry = 0, geometry_textured = 0, shadow = 0, particles = 0, particle_vectors = 0,
         lighting = 0, forward = 0, forward_textured = 0, background = 0;
  GLuint tile_vao = 0, tile_buffer = 0;  // the shading pass's screen tiles
  std::size_t tile_capacity = 0;          // floats the buffer holds
  std::vector<std::pair<GLint, GLsizei>> tile_lists;  // first vertex and count of each list uploaded
  GLuint motion_buffer = 0;               // the lighting's per-id motion matrices
  GLuint motion_texture = 0;              // the same as a buffer texture (unit 6)
  std::size_t motion_capacity = 0;        // matrices it holds
  ~Programs() {
    for (GLuint p : {geometry, geometry_textured, shadow, particles, particle_vectors, lighting, forward,
                     forward_textured, background})
      if (p != 0) glDeleteProgram(p);
    if (tile_vao != 0) glDeleteVertexArrays(1, &tile_vao);
    if (motion_texture != 0) glDeleteTextures(1, &motion_texture);
    for (GLuint b : {tile_buffer, motion_buffer})
      if (b != 0) glDeleteBuffers(1, &b);
  }
};


// The AOVs one read-back copies out of the frame targets.
struct ReadBack {
  bool color = false, depth = false, normal = false, position = false, id = false, vectors = false;
};

// One frame's camera transforms.
struct FrameView {
  Mat4 view, view_projection;  // OpenGL's (y up, depth -1..1): the EXR's and the vectors'
  Mat4 draw_view_projection;   // reversed depth, top row first: what is drawn with
  Mat4 before, after;          // view_projection of the previous and next frames' cameras
};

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

// Clip y negated: the first framebuffer row is then the top of the picture, the
// row order of FrameImage, so nothing is flipped after reading back. It mirrors
// the winding too, which is why the passes that cull set glFrontFace(GL_CW).
Mat4 top_row_first(const Mat4& view_projection) {
  Mat4 m = view_projection;
  for (int column = 0; column < 4; ++column) m[column * 4 + 1] = -m[column * 4 + 1];
  return m;
}


// The world-space view ray through framebuffer point ndc (-1..1, y down the picture)
// is forward + ndc.x * x + ndc.y * y, one unit long along the view direction: the
// shading passes get these as uniforms, fill_positions uses them on the CPU.
struct ViewRays {
  Vec3 forward, x, y;
};

ViewRays view_rays(const Camera& camera, int width, int height) {
  const CameraBasis b = basis(camera);
  const double tan_half = std::tan(camera.yfov * 0.5);
  const double aspect = double(width) / height;
  return {b.forward, b.right * (tan_half * aspect), b.up * -tan_half};  // framebuffer y runs down the picture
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
  PartAnimation animation;           // what load kept of the input: which track moves which part
  std::vector<Vec3> scenery_corners;  // of the scenery's box, for the shadow map's depth range
  Track track;
  std::vector<SceneLight> lights;
  Sphere bounds;
  bool loaded = false;
  std::vector<float> normal_z;  // read-back scratch, kept so that its pages stay mapped
  FrameImage sub_frame;         // a motion-blur sample's colour, likewise
  std::vector<int> lighting_kinds;  // what programs->lighting was made for
  int lighting_shadow = -1;

  ~State() {
    if (context && !context->make_current()) return;  // leak rather than touch another context
    particles.reset();
    scene.reset();
    programs.reset();
    targets.reset();
  }
  Status init();
  ReadBack aovs() const;
  void shadow_pass(const LightSet& lights, Mat4& shadow_matrix);
  void geometry_pass(const Mat4& view_projection);
  void draw_materials(GLuint plain, GLuint textured);
  void shading_pass(const Camera& camera, const LightSet& lights, const Mat4& shadow_matrix,
                    const TileCover& cover, const PixelRect& drawn);
  void background_pass(const PixelRect& drawn);
  void begin_frame_targets();
  void draw_background(std::size_t list);
  void set_background(GLuint program);
  Status use_lighting_program(const LightSet& lights);
  Status use_gbuffer_layout(bool compact);
  void set_view_uniforms(const Camera& camera);
  void set_lighting_uniforms(GLuint program, const Camera& camera, const LightSet& lights, const Mat4& shadow_matrix);
  bool forward() const;
  void forward_pass(const Camera& camera, const FrameView& view, const LightSet& lights, const Mat4& shadow_matrix,
                    const PixelRect& drawn);
  void upload_tiles(std::initializer_list<const std::vector<float>*> lists);
  void draw_tiles(std::size_t list);
  // Binds a sprite program (particles, particle_vectors) with the camera's billboard axes.
  void use_sprite_program(GLuint program, const Camera& camera, const Mat4& view_projection);
  void particle_pass(const std::vector<ParticleInstance>& sorted, const Camera& camera, const Mat4& view_projection);
  void particle_vector_pass(const std::vector<ParticleInstance>& sorted, const Camera& camera,
                            const Mat4& view_projection);
  void set_motion(int frame, const std::vector<Mat4>& poses, const FrameView& view);
  void clear_gbuffer();
  PixelRect draw(double time, const Camera& camera, const FrameView& view, const LightSet& lights, bool vectors);
  void read_back(FrameImage& image, const PixelRect& drawn, const Camera& camera, const ReadBack& what);
  void fill_outside(FrameImage& image, const PixelRect& drawn, const ReadBack& what);
  std::array<float, 4> premultiplied_background() const;
  void fill_positions(FrameImage& image, const PixelRect& drawn, const Camera& camera) const;
  void blur_beauty(int frame, const Camera& camera, const FrameView& view, const LightSet& lights, FrameImage& image);
  Status render(int frame, const Camera& camera, FrameImage& image, const CameraMotion* motion);
};

namespace {

Status check_settings(const RenderSettings& s) {
  if (s.width < 1 || s.height < 1 || s.width > 16384 || s.height > 16384)
    return input_error("image size must be 1..16384 pixels a side");
  if (s.samples < 1) return input_error("samples must be at least 1");
  if (!(s.shadow_tolerance_texels >= 0 && s.shadow_tolerance_texels <= 64))
    return input_error("the shadow casters' tolerance must be 0..64 shadow-map texels");
  return {};
}

int max_samples() {
  GLint color = 1, depth = 1, integer = 1;
  glGetIntegerv(GL_MAX_COLOR_TEXTURE_SAMPLES, &color);
  glGetIntegerv(GL_MAX_DEPTH_TEXTURE_SAMPLES, &depth);
  glGetIntegerv(GL_MAX_INTEGER_SAMPLES, &integer);
  return std::min({color, depth, integer});
}

}  // namespace

// The frame's targets and the programs that write and read the G-buffer, for the
// compact layout or the wide one (see kGeometryFragment); remade only on a change.
Status Renderer::State::use_gbuffer_layout(bool compact) {
  if (targets && targets->compact_gbuffer == compact) return {};
  targets = std::make_unique<RenderTargets>();
  if (Status s = targets->create(settings.width, settings.height, settings.samples, settings.vectors, compact); !s)
    return s;
  for (bool textured : {false, true}) {
    GLuint& slot = textured ? programs->geometry_textured : programs->geometry;
    Result<GLuint> p = build_geometry_program(textured, compact);
    if (!p) return p.error();
    if (slot != 0) glDeleteProgram(slot);
    slot = *p;
  }
  if (programs->lighting != 0) glDeleteProgram(programs->lighting);
  programs->lighting = 0;  // use_lighting_program makes it for the new layout
  return {};
}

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
  const Spec specs[] = {{&programs->shadow, kShadowVertex, kShadowFragment, "shadow"},
                        {&programs->particles, kParticleVertex, kParticleFragment, "particles"},
                        {&programs->particle_vectors, kParticleVertex, kParticleVectorFragment, "particle vectors"}};
  for (const Spec& s : specs) {
    Result<GLuint> p = build_program(s.vs, s.fs, s.name);
    if (!p) return p.error();
    *s.out = *p;
  }
  glCreateVertexArrays(1, &programs->tile_vao);
  glEnableVertexArrayAttrib(programs->tile_vao, 0);
  glVertexArrayAttribFormat(programs->tile_vao, 0, 2, GL_FLOAT, GL_FALSE, 0);
  glVertexArrayAttribBinding(programs->tile_vao, 0, 0);
  if (Status s = use_gbuffer_layout(false); !s) return s;
  Result<GLuint> background = build_background_program(settings.vectors);
  if (!background) return background.error();
  programs->background = *background;
  particles = std::make_unique<ParticlesGpu>();
  particles->create();
  scene = std::make_unique<SceneGpu>();
  if (glGetError() != GL_NO_ERROR) return internal_error("OpenGL: setting up the renderer failed");
  return {};
}

ReadBack Renderer::State::aovs() const {
  return {settings.color, settings.depth, settings.normal, settings.position, settings.id, settings.vectors};
}

// Orthographic depth map from the shadowed directional light, fitted to the whole
// animation's bounds so it does not swim from frame to frame. Across the light it
// covers the parts' bounding sphere only (every shadow a part casts lies in it, in
// the light's view, however far it falls), never the scenery: a floor quad 20 times
// the scene's size would blur the pieces' shadows 20 times. Along the light it
// reaches the scenery too, so a floor below receives and a wall above casts.
void Renderer::State::shadow_pass(const LightSet& lights, Mat4& shadow_matrix) {
  const double r = bounds.radius;
  Vec3 d{lights.direction[3 * lights.shadow], lights.direction[3 * lights.shadow + 1],
         lights.direction[3 * lights.shadow + 2]};
  const Vec3 eye = bounds.centre - d * (2 * r);
  const Mat4 view = look_at(eye, bounds.centre, safe_up(d, {0, 1, 0}));
  double znear = r * 0.9, zfar = r * 3.1;
  const Vec3 along = normalized(d);
  for (const Vec3& corner : scenery_corners) {
    const double depth = dot(corner - eye, along);
    znear = std::min(znear, depth - r * 0.01);
    zfar = std::max(zfar, depth + r * 0.01);
  }
  const Mat4 view_projection = multiply(orthographic(-r, r, -r, r, znear, zfar), view);
  const Mat4 to_unit{0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 0.5, 0, 0.5, 0.5, 0.5, 1};
  shadow_matrix = multiply(to_unit, view_projection);
  glBindFramebuffer(GL_FRAMEBUFFER, targets->shadow_fbo);
  glViewport(0, 0, kShadowMapSize, kShadowMapSize);
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.5f, 2.0f);
  glUseProgram(programs->shadow);
  set_matrix(programs->shadow, "u_view_projection", view_projection);
  // Faces turned away from the light are hidden behind the ones turned to it on a
  // closed part, and llvmpipe's cost here is per triangle: cull them there. Open
  // parts and double-sided materials cast from both sides.
  glEnable(GL_CULL_FACE);
  scene->draw_shadow_casters(true);
  glDisable(GL_CULL_FACE);
  scene->draw_shadow_casters(false);
  glDisable(GL_POLYGON_OFFSET_FILL);
}

void Renderer::State::geometry_pass(const Mat4& view_projection) {
  for (GLuint p : {programs->geometry, programs->geometry_textured}) set_matrix(p, "u_view_projection", view_projection);
  draw_materials(programs->geometry, programs->geometry_textured);
}

// Each material's triangles with `plain` or, when it has a base colour texture,
// `textured`, its factors set and its faces culled unless double-sided.
void Renderer::State::draw_materials(GLuint plain, GLuint textured) {
  glFrontFace(GL_CW);  // see top_row_first
  const std::vector<GpuMaterial>& materials = scene->materials();
  for (std::size_t index = 0; index < materials.size(); ++index) {
    const GpuMaterial& m = materials[index];
    if (m.index_count == 0) continue;
    const GLuint p = m.texture != 0 ? textured : plain;
    glUseProgram(p);
    glProgramUniform1ui(p, loc(p, "u_material"), GLuint(index));  // the compact G-buffer's (kGeometryFragment)
    if (m.double_sided) glDisable(GL_CULL_FACE); else glEnable(GL_CULL_FACE);
    glProgramUniform4fv(p, loc(p, "u_base_color"), 1, m.base_color.data());
    glProgramUniform1f(p, loc(p, "u_metallic"), m.metallic);
    glProgramUniform1f(p, loc(p, "u_roughness"), m.roughness);
    glBindTextureUnit(0, m.texture);
    scene->draw(m);
  }
  glDisable(GL_CULL_FACE);
  glFrontFace(GL_CCW);
}

// The G-buffer into the frame targets over `drawn`: the background where no sample
// shows a part, then on the tiles parts cover the lit colour, ids, normal + Z, depth
// and vectors (see shaders.cpp). At one sample the frame's depth is the G-buffer's,
// which the depth test then reads instead of a stencil: the background's tiles (z 0)
// pass only where it is 0 (no part), the lighting's only where it is not, and
// neither writes it.
void Renderer::State::shading_pass(const Camera& camera, const LightSet& lights, const Mat4& shadow_matrix,
                                   const TileCover& cover, const PixelRect& drawn) {
  if (drawn.empty()) return;
  begin_frame_targets();
  const std::vector<float> rect = rect_triangles(drawn, settings.width, settings.height);
  upload_tiles({&rect, &cover.triangles});
  const bool depth_tested = targets->frame_shares_depth;
  if (depth_tested) {
    glDepthMask(GL_FALSE);
    glDepthFunc(GL_GEQUAL);  // the tiles' depth is 0: where the G-buffer's is too, no part
  }
  draw_background(0);
  if (!cover.triangles.empty()) {
    if (depth_tested) glDepthFunc(GL_LESS);
    set_view_uniforms(camera);
    set_lighting_uniforms(programs->lighting, camera, lights, shadow_matrix);
    for (int i = 0; i < 2; ++i) glBindTextureUnit(GLuint(2 + i), targets->gbuffer[i]);
    scene->bind_material_table(5);
    glBindTextureUnit(1, targets->shadow_map);
    glUseProgram(programs->lighting);
    draw_tiles(1);
  }
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_GREATER);  // for the particles: reversed depth
}

// At one sample a pixel the parts can be lit as they are drawn (see renderer.h).
// Automatic picks that where triangles are large on screen: measured at 1920x1080
// (docs/performance.md), the forward pass was 10-40% faster on 18,780 triangles and
// 15% slower on 236,288, whose triangles are a few pixels each (llvmpipe then shades
// many part-empty blocks of pixels, where the deferred lighting shades whole ones).
bool Renderer::State::forward() const {
  if (targets->samples_used != 1 || settings.shading == Shading::Deferred) return false;
  if (settings.shading == Shading::Forward) return true;
  const double pixels = double(settings.width) * settings.height;
  return double(scene->triangle_count()) < kForwardTrianglesPerPixel * pixels;
}

// The lighting programs are compiled for the kinds of the lights and which one casts
// the shadow; they are remade only when those change (a new scene's lights).
Status Renderer::State::use_lighting_program(const LightSet& lights) {
  const std::vector<int> kinds(lights.kind, lights.kind + lights.count);
  const int shadow = scene->triangle_count() > 0 ? lights.shadow : -1;
  const bool same_lights = programs->lighting != 0 && kinds == lighting_kinds && shadow == lighting_shadow;
  if (same_lights && (!forward() || programs->forward != 0)) return {};
  auto replace = [](GLuint& slot, Result<GLuint> program) -> Status {
    if (!program) return program.error();
    if (slot != 0) glDeleteProgram(slot);
    slot = *program;
    return {};
  };
  const int samples = targets->samples_used;
  if (Status s = replace(programs->lighting, build_lighting_program(samples, targets->compact_gbuffer,
                                                                     settings.vectors, kinds, shadow));
      !s)
    return s;
  if (forward()) {
    for (bool textured : {false, true}) {
      GLuint& slot = textured ? programs->forward_textured : programs->forward;
      if (Status s = replace(slot, build_forward_program(textured, settings.vectors, kinds, shadow)); !s) return s;
    }
  }
  lighting_kinds = kinds;
  lighting_shadow = shadow;
  return {};
}

// One sample a pixel: each material's parts drawn and lit straight into the frame
// targets, with the depth test deciding what is seen (no G-buffer, no resolve).
void Renderer::State::forward_pass(const Camera& camera, const FrameView& view, const LightSet& lights,
                                   const Mat4& shadow_matrix, const PixelRect& drawn) {
  background_pass(drawn);
  scene->bind();  // after the background's tiles
  const ViewRays rays = view_rays(camera, settings.width, settings.height);
  for (GLuint p : {programs->forward, programs->forward_textured}) {
    set_lighting_uniforms(p, camera, lights, shadow_matrix);
    set_matrix(p, "u_view_projection", view.draw_view_projection);
    set_vec3(p, "u_forward", rays.forward);
    set_matrix(p, "u_view_projection_now", view.view_projection);
    glProgramUniform2f(p, loc(p, "u_viewport"), float(settings.width), float(settings.height));
  }
  glBindTextureUnit(1, targets->shadow_map);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);  // reversed depth
  glDepthMask(GL_TRUE);
  draw_materials(programs->forward, programs->forward_textured);
}

// What the lighting pass needs to turn a sample's depth into a world position.
void Renderer::State::set_view_uniforms(const Camera& camera) {
  const ViewRays rays = view_rays(camera, settings.width, settings.height);
  const std::array<double, 2> depth = depth_to_view(camera);
  const GLuint p = programs->lighting;
  const std::vector<int>& order = targets->sample_order;
  glProgramUniform1iv(p, loc(p, "u_order"), GLsizei(order.size()), order.data());
  glProgramUniform2fv(p, loc(p, "u_sample_position"), GLsizei(order.size()), targets->sample_positions.data());
  glProgramUniform2f(p, loc(p, "u_viewport"), float(settings.width), float(settings.height));
  set_vec3(p, "u_forward", rays.forward);
  set_vec3(p, "u_ray_x", rays.x);
  set_vec3(p, "u_ray_y", rays.y);
  glProgramUniform2f(p, loc(p, "u_depth_to_view"), float(depth[0]), float(depth[1]));
}

void Renderer::State::set_lighting_uniforms(GLuint p, const Camera& camera, const LightSet& lights,
                                            const Mat4& shadow_matrix) {
  set_background(p);
  set_vec3(p, "u_eye", camera.eye);
  set_vec3(p, "u_ambient", lights.ambient);
  glProgramUniform3fv(p, loc(p, "u_light_position"), kMaxLights, lights.position);
  glProgramUniform3fv(p, loc(p, "u_light_direction"), kMaxLights, lights.direction);
  glProgramUniform3fv(p, loc(p, "u_light_radiance"), kMaxLights, lights.radiance);
  glProgramUniform1fv(p, loc(p, "u_light_range"), kMaxLights, lights.range);
  glProgramUniform2fv(p, loc(p, "u_light_cone"), kMaxLights, lights.cone);
  set_matrix(p, "u_shadow_matrix", shadow_matrix);
  glProgramUniform1f(p, loc(p, "u_shadow_texel"), 1.0f / kShadowMapSize);
  // About two shadow texels in world units: enough against acne at 2048^2.
  glProgramUniform1f(p, loc(p, "u_shadow_bias"), float(4.0 * bounds.radius / kShadowMapSize));
}

// The background colour premultiplied, as the targets and the image hold it.
std::array<float, 4> Renderer::State::premultiplied_background() const {
  const auto& bg = settings.background;
  return {float(bg[0] * bg[3]), float(bg[1] * bg[3]), float(bg[2] * bg[3]), float(bg[3])};
}

// The premultiplied background colour, u_background.
void Renderer::State::set_background(GLuint p) {
  glProgramUniform4fv(p, loc(p, "u_background"), 1, premultiplied_background().data());
}

// Background colour, normal 0 and Z +inf, id 0, depth 0 (far): what the forward pass
// leaves where it draws nothing. Only inside `drawn`: read_back fills the rest.
void Renderer::State::background_pass(const PixelRect& drawn) {
  if (drawn.empty()) return;
  begin_frame_targets();
  const std::vector<float> rect = rect_triangles(drawn, settings.width, settings.height);
  upload_tiles({&rect});
  draw_background(0);
}

// The frame targets bound for the passes that write every pixel they draw, depth
// included (the depth particles are tested against).
void Renderer::State::begin_frame_targets() {
  glBindFramebuffer(GL_FRAMEBUFFER, targets->frame_fbo);
  glViewport(0, 0, settings.width, settings.height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  glDepthMask(GL_TRUE);
}

// The background over uploaded tile list `list` (see kBackgroundFragment).
void Renderer::State::draw_background(std::size_t list) {
  set_background(programs->background);
  glUseProgram(programs->background);
  draw_tiles(list);
}

// The frame's screen triangles (lists of clip-space x, y pairs), one list after
// another, uploaded at once: writing the buffer while a draw of the frame still reads
// it would make llvmpipe finish that draw first. draw_tiles(k) then draws list k.
void Renderer::State::upload_tiles(std::initializer_list<const std::vector<float>*> lists) {
  Programs& p = *programs;
  std::vector<float> all;
  p.tile_lists.clear();
  for (const std::vector<float>* list : lists) {
    p.tile_lists.push_back({GLint(all.size() / 2), GLsizei(list->size() / 2)});
    all.insert(all.end(), list->begin(), list->end());
  }
  if (all.size() > p.tile_capacity) {
    if (p.tile_buffer != 0) glDeleteBuffers(1, &p.tile_buffer);
    p.tile_capacity = std::max<std::size_t>(all.size(), 4096);
    glCreateBuffers(1, &p.tile_buffer);
    glNamedBufferStorage(p.tile_buffer, GLsizeiptr(p.tile_capacity * sizeof(float)), nullptr, GL_DYNAMIC_STORAGE_BIT);
    glVertexArrayVertexBuffer(p.tile_vao, 0, p.tile_buffer, 0, 2 * sizeof(float));
  }
  if (!all.empty()) glNamedBufferSubData(p.tile_buffer, 0, GLsizeiptr(all.size() * sizeof(float)), all.data());
}

void Renderer::State::draw_tiles(std::size_t list) {
  const auto [first, count] = programs->tile_lists[list];
  if (count == 0) return;
  glBindVertexArray(programs->tile_vao);
  glDrawArrays(GL_TRIANGLES, first, count);
}

void Renderer::State::use_sprite_program(GLuint program, const Camera& camera, const Mat4& view_projection) {
  const CameraBasis b = basis(camera);
  glUseProgram(program);
  set_matrix(program, "u_view_projection", view_projection);
  set_vec3(program, "u_right", b.right);
  set_vec3(program, "u_up", b.up);
}

void Renderer::State::particle_pass(const std::vector<ParticleInstance>& sorted, const Camera& camera,
                                    const Mat4& view_projection) {
  if (sorted.empty()) return;
  use_sprite_program(programs->particles, camera, view_projection);
  // Colour only: particles have no id, normal or Z, and never hide what is behind.
  for (GLuint a : {1, 2, 3}) glColorMaski(a, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glDepthMask(GL_FALSE);
  glEnablei(GL_BLEND, 0);
  glBlendFunci(0, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  particles->draw(sorted);
  glDisablei(GL_BLEND, 0);
  glDepthMask(GL_TRUE);
  for (GLuint a : {1, 2, 3}) glColorMaski(a, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

// The particles' vectors over the parts' ones, unblended (see kParticleVectorFragment).
void Renderer::State::particle_vector_pass(const std::vector<ParticleInstance>& sorted, const Camera& camera,
                                           const Mat4& view_projection) {
  if (sorted.empty()) return;
  use_sprite_program(programs->particle_vectors, camera, view_projection);
  for (GLuint a : {0, 1, 2}) glColorMaski(a, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glDepthMask(GL_FALSE);
  particles->draw(sorted);
  glDepthMask(GL_TRUE);
  for (GLuint a : {0, 1, 2}) glColorMaski(a, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

// The lighting's motion matrices for `frame`, whose poses are `poses`.
void Renderer::State::set_motion(int frame, const std::vector<Mat4>& poses, const FrameView& view) {
  const std::vector<std::array<float, 16>> m =
      motion_matrices(poses_at(track, animation, frame - 1), poses, poses_at(track, animation, frame + 1),
                      view.before, view.after);
  Programs& p = *programs;
  if (m.size() > p.motion_capacity) {
    if (p.motion_buffer != 0) glDeleteBuffers(1, &p.motion_buffer);
    p.motion_capacity = m.size();
    glCreateBuffers(1, &p.motion_buffer);
    glNamedBufferStorage(p.motion_buffer, GLsizeiptr(m.size() * 64), nullptr, GL_DYNAMIC_STORAGE_BIT);
    if (p.motion_texture != 0) glDeleteTextures(1, &p.motion_texture);
    glCreateTextures(GL_TEXTURE_BUFFER, 1, &p.motion_texture);
    glTextureBuffer(p.motion_texture, GL_RGBA32F, p.motion_buffer);
  }
  glNamedBufferSubData(p.motion_buffer, 0, GLsizeiptr(m.size() * 64), m.data());
  glBindTextureUnit(6, p.motion_texture);
  set_matrix(p.lighting, "u_view_projection_now", view.view_projection);
}

namespace {

// Calls fill(begin, end) for the runs of pixel indices of rectangle `outer` that are
// outside rectangle `inner`, in an image w pixels wide.
template <class Fill>
void for_each_outside(const PixelRect& inner, const PixelRect& outer, int w, Fill fill) {
  const std::size_t width = std::size_t(w);
  const auto run = [&](int y, int x0, int x1) {
    if (x0 < x1) fill(std::size_t(y) * width + std::size_t(x0), std::size_t(y) * width + std::size_t(x1));
  };
  for (int y = outer.y0; y < outer.y1; ++y) {
    if (inner.empty() || y < inner.y0 || y >= inner.y1) {
      run(y, outer.x0, outer.x1);
      continue;
    }
    run(y, outer.x0, std::min(outer.x1, inner.x0));
    run(y, std::max(outer.x0, inner.x1), outer.x1);
  }
}

// glReadPixels of rectangle r into an image-sized array of w-pixel rows.
template <class T>
void read_rect(const PixelRect& r, int w, GLenum format, GLenum type, int channels, T* image) {
  glPixelStorei(GL_PACK_ROW_LENGTH, w);
  glReadPixels(r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0, format, type,
               image + (std::size_t(r.y0) * std::size_t(w) + std::size_t(r.x0)) * std::size_t(channels));
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
}

}  // namespace

// P from Z: the point at camera-space depth Z on the view ray through each pixel's
// centre (the rays the shading passes use, with framebuffer y down the picture).
void Renderer::State::fill_positions(FrameImage& image, const PixelRect& drawn, const Camera& camera) const {
  const ViewRays rays = view_rays(camera, settings.width, settings.height);
  const int w = targets->width, h = targets->height;
  for (int y = drawn.y0; y < drawn.y1; ++y) {
    const Vec3 row_ray = rays.forward + rays.y * ((y + 0.5) / h * 2 - 1);
    for (int x = drawn.x0; x < drawn.x1; ++x) {
      const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
      const double z = normal_z[i * 4 + 3];
      const Vec3 p = std::isfinite(z) ? camera.eye + (row_ray + rays.x * ((x + 0.5) / w * 2 - 1)) * z : Vec3{};
      image.position[i * 3] = float(p.x), image.position[i * 3 + 1] = float(p.y), image.position[i * 3 + 2] = float(p.z);
    }
  }
}

namespace {

// The background values of the arrays `what` names, at pixel indices [begin, end).
void fill_background(FrameImage& image, const ReadBack& what, const std::array<float, 4>& background,
                     std::size_t begin, std::size_t end) {
  if (what.color) {
    float* rgba = image.rgba.data() + begin * 4;  // a plain loop the compiler vectorises
    for (std::size_t i = 0; i < (end - begin) * 4; ++i) rgba[i] = background[i % 4];
  }
  if (what.depth)
    std::fill(image.depth.begin() + begin, image.depth.begin() + end, std::numeric_limits<float>::infinity());
  if (what.normal) std::fill(image.normal.begin() + begin * 3, image.normal.begin() + end * 3, 0.0f);
  if (what.position) std::fill(image.position.begin() + begin * 3, image.position.begin() + end * 3, 0.0f);
  if (what.id) std::fill(image.id.begin() + begin, image.id.begin() + end, 0u);
  if (what.vectors) std::fill(image.motion.begin() + begin * 4, image.motion.begin() + end * 4, 0.0f);
}

}  // namespace

// The background outside `drawn`, into arrays sized for `what`. Where the image holds
// it already (image.background, from this renderer's last frame into it, for arrays
// that kept their size) only the pixels inside that frame's rectangle are written:
// filling a 1080p frame's background afresh took 13-24 ms of every frame (the
// benchmark's torus, one thread) on a rectangle that barely moves.
void Renderer::State::fill_outside(FrameImage& image, const PixelRect& drawn, const ReadBack& what) {
  const int w = targets->width, h = targets->height;
  const std::size_t n = std::size_t(w) * std::size_t(h);
  const std::array<float, 4> background = premultiplied_background();
  const BackgroundOutside& known = image.background;
  const bool marked = known.known && known.colour == background && image.width == w && image.height == h;
  // Which arrays hold the background outside the mark, and which need it everywhere.
  auto kept = [&](bool wanted, std::size_t size, std::size_t per_pixel) {
    return wanted && marked && size == n * per_pixel;
  };
  const ReadBack held{kept(what.color, image.rgba.size(), 4),     kept(what.depth, image.depth.size(), 1),
                      kept(what.normal, image.normal.size(), 3),  kept(what.position, image.position.size(), 3),
                      kept(what.id, image.id.size(), 1),          kept(what.vectors, image.motion.size(), 4)};
  const ReadBack fresh{what.color && !held.color,       what.depth && !held.depth, what.normal && !held.normal,
                       what.position && !held.position, what.id && !held.id,       what.vectors && !held.vectors};
  image.width = w;
  image.height = h;
  image.rgba.resize(what.color ? n * 4 : 0);
  image.depth.resize(what.depth ? n : 0);
  image.normal.resize(what.normal ? n * 3 : 0);
  image.position.resize(what.position ? n * 3 : 0);
  image.id.resize(what.id ? n : 0);
  image.motion.resize(what.vectors ? n * 4 : 0);
  const PixelRect frame{0, 0, w, h}, before{known.x0, known.y0, known.x1, known.y1};
  const auto fill = [&](const ReadBack& arrays) {
    return [&, arrays](std::size_t b, std::size_t e) { fill_background(image, arrays, background, b, e); };
  };
  for_each_outside(drawn, frame, w, fill(fresh));
  if (marked) for_each_outside(drawn, before, w, fill(held));
  image.background = {true, drawn.x0, drawn.y0, drawn.x1, drawn.y1, background};
}

// Into `image`'s own vectors: resizing them to the size they had keeps their
// memory, and a 1080p frame that allocated anew would spend tens of milliseconds
// on page faults alone. Only `drawn` is read back (every target has the format it
// is read in, so that is a plain copy); the rest is background (fill_outside).
void Renderer::State::read_back(FrameImage& image, const PixelRect& drawn, const Camera& camera, const ReadBack& what) {
  const int w = targets->width;
  const std::size_t n = std::size_t(w) * std::size_t(targets->height);
  // llvmpipe rasterises the frame's last passes once they are flushed, on its own
  // threads, while this one fills the background outside `drawn`.
  glFlush();
  fill_outside(image, drawn, what);
  if (drawn.empty()) return;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, targets->frame_fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  if (what.color) {
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    read_rect(drawn, w, GL_RGBA, GL_FLOAT, 4, image.rgba.data());
  }
  if (what.depth || what.normal || what.position) {
    normal_z.resize(n * 4);
    glReadBuffer(GL_COLOR_ATTACHMENT1);
    read_rect(drawn, w, GL_RGBA, GL_FLOAT, 4, normal_z.data());
    for (int y = drawn.y0; y < drawn.y1; ++y) {
      const std::size_t row = std::size_t(y) * std::size_t(w);
      if (what.depth)
        for (std::size_t i = row + drawn.x0; i < row + drawn.x1; ++i) image.depth[i] = normal_z[i * 4 + 3];
      if (what.normal)
        for (std::size_t i = row + drawn.x0; i < row + drawn.x1; ++i)
          for (int c = 0; c < 3; ++c) image.normal[i * 3 + c] = normal_z[i * 4 + c];
    }
    if (what.position) fill_positions(image, drawn, camera);
  }
  if (what.id) {
    glReadBuffer(GL_COLOR_ATTACHMENT2);
    read_rect(drawn, w, GL_RED_INTEGER, GL_UNSIGNED_INT, 1, image.id.data());
  }
  if (what.vectors) {
    glReadBuffer(GL_COLOR_ATTACHMENT3);
    read_rect(drawn, w, GL_RGBA, GL_FLOAT, 4, image.motion.data());
  }
}

// Depth 0 (far, reversed) only: a sample still at depth 0 is one no part was drawn
// on, which the shading passes read as id 0 (fetch_ids), so the packed surface is
// never cleared (at 4x MSAA that clear would write 16 bytes a sample).
void Renderer::State::clear_gbuffer() {
  glBindFramebuffer(GL_FRAMEBUFFER, targets->gbuffer_fbo);
  glViewport(0, 0, settings.width, settings.height);
  const GLfloat far_depth = 0.0f;  // reversed depth
  glClearNamedFramebufferfv(targets->gbuffer_fbo, GL_DEPTH, 0, &far_depth);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);
  glDepthMask(GL_TRUE);
}

// Every pass for the scene at `time` (frames): shadow map, G-buffer, shading, particles.
// Returns where anything was drawn; the frame targets hold the result.
PixelRect Renderer::State::draw(double time, const Camera& camera, const FrameView& view, const LightSet& lights,
                                bool vectors) {
  const std::vector<Mat4> poses = poses_at(track, animation, time);
  const std::vector<std::array<float, 16>> part_models = to_float(poses);
  scene->set_models(part_models);
  scene->bind();
  Mat4 shadow_matrix = identity_mat4();
  glClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);  // the shadow map's depth is not reversed
  if (lights.shadow >= 0 && scene->triangle_count() > 0) shadow_pass(lights, shadow_matrix);
  glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);  // reversed depth from here on

  const bool lit_as_drawn = forward();
  if (!lit_as_drawn) {
    clear_gbuffer();
    scene->bind();
    geometry_pass(view.draw_view_projection);
    // llvmpipe rasterises what was drawn once it is flushed, on its own threads, while
    // this one works out the tiles to shade.
    glFlush();
  } else {
    glFlush();  // the shadow map rasterises while this thread works out the tiles
  }
  const TileCover cover =
      covered_tiles(scene->screen_geometry(), part_models, view.draw_view_projection, settings.width, settings.height);
  const ParticleMotion motion{view.before, view.view_projection, view.after, settings.width, settings.height};
  const std::vector<ParticleInstance> sorted =
      sorted_particles(track, time, camera.eye, basis(camera).forward, vectors ? &motion : nullptr);
  // Where anything is drawn: particles can be anywhere.
  const PixelRect drawn = sorted.empty() ? cover.bounds : PixelRect{0, 0, settings.width, settings.height};
  if (vectors) set_motion(int(time), poses, view);
  if (lit_as_drawn) {
    forward_pass(camera, view, lights, shadow_matrix, drawn);
  } else {
    shading_pass(camera, lights, shadow_matrix, cover, drawn);
  }
  particle_pass(sorted, camera, view.draw_view_projection);
  if (vectors) particle_vector_pass(sorted, camera, view.draw_view_projection);
  glClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
  return drawn;
}

// The beauty as the mean of the shutter's sub-frame renders (see renderer.h). A
// sample that falls on the frame itself reuses its colour.
void Renderer::State::blur_beauty(int frame, const Camera& camera, const FrameView& view, const LightSet& lights,
                                  FrameImage& image) {
  const int n = settings.motion_samples;
  const double last = std::max(track.frames - 1, 0);
  std::vector<float> sum(image.rgba.size(), 0.0f);
  for (int i = 0; i < n; ++i) {
    const double time = std::clamp(frame + settings.motion_blur * ((i + 0.5) / n - 0.5), 0.0, last);
    const std::vector<float>* colour = &image.rgba;
    if (time != frame) {
      const PixelRect drawn = draw(time, camera, view, lights, false);
      read_back(sub_frame, drawn, camera, ReadBack{.color = true});
      colour = &sub_frame.rgba;
    }
    for (std::size_t k = 0; k < sum.size(); ++k) sum[k] += (*colour)[k];
  }
  const float scale = 1.0f / float(n);
  for (std::size_t k = 0; k < sum.size(); ++k) image.rgba[k] = sum[k] * scale;
  image.background.known = false;  // a mean of backgrounds need not be the background to the bit
}

Status Renderer::State::render(int frame, const Camera& camera, FrameImage& image, const CameraMotion* motion) {
  if (!loaded) return internal_error("render() called before load()");
  const int frames = std::max(track.frames, 1);
  if (frame < 0 || frame >= frames)
    return input_error("frame " + std::to_string(frame) + " is outside 0.." + std::to_string(frames - 1));
  if (Status s = validate_camera(camera); !s) return s;
  if (Status s = context->make_current(); !s) return s;
  const double aspect = double(settings.width) / settings.height;
  FrameView view;
  view.view = view_matrix(camera);
  view.view_projection = multiply(projection_matrix(camera, aspect), view.view);
  // Drawn with reversed depth and the top row first; the EXR's worldToNDC is
  // OpenGL's usual projection.
  view.draw_view_projection = top_row_first(multiply(reversed_depth_projection(camera, aspect), view.view));
  view.before = view.after = view.view_projection;
  if (motion) {
    if (Status s = validate_camera(motion->previous); !s) return s;
    if (Status s = validate_camera(motion->next); !s) return s;
    view.before = multiply(projection_matrix(motion->previous, aspect), view_matrix(motion->previous));
    view.after = multiply(projection_matrix(motion->next, aspect), view_matrix(motion->next));
  }
  const LightSet lights = this->lights.empty() ? default_lights(camera) : scene_lights(this->lights);
  if (Status s = use_lighting_program(lights); !s) return s;
  const PixelRect drawn = draw(frame, camera, view, lights, settings.vectors);
  read_back(image, drawn, camera, aovs());
  const bool blurred = settings.motion_blur > 0 && track.frames > 1 && settings.color;
  if (blurred) blur_beauty(frame, camera, view, lights, image);
  if (glGetError() != GL_NO_ERROR) return internal_error("OpenGL: drawing frame " + std::to_string(frame) + " failed");
  image.frame = frame;
  image.world_to_camera = row_major(view.view);
  image.world_to_ndc = row_major(view.view_projection);
  return {};
}

Renderer::Renderer(std::unique_ptr<State> state) : state_(std::move(state)) {}
Renderer::~Renderer() = default;

Result<std::unique_ptr<Renderer>> Renderer::create(const RenderSettings& settings) {
  return guard("", "starting the renderer", [&]() -> Result<std::unique_ptr<Renderer>> {
    if (Status s = check_settings(settings); !s) return s.error();
    auto state = std::make_unique<State>();
    state->settings = settings;
    Result<std::unique_ptr<GlContext>> context = GlContext::create(settings.device);
    if (!context) return context.error();
    state->context = std::move(*context);
    if (Status s = state->init(); !s) return s.error();
    return std::unique_ptr<Renderer>(new Renderer(std::move(state)));
  });
}

Status Renderer::load(const RenderInput& input, const std::vector<DecodedImage>& textures) {
  return guard("", "loading the scene", [&]() -> Status {
    State& s = *state_;
    if (Status c = s.context->make_current(); !c) return c;
    s.loaded = false;
    // The shadow map spans the animation's bounding sphere (shadow_pass).
    s.bounds = animation_bounds(input);
    const double shadow_texel = 2 * s.bounds.radius / kShadowMapSize;
    const float shadow_tolerance = float(s.settings.shadow_tolerance_texels * shadow_texel);
    if (Status u = s.scene->upload(input.scene, textures, {shadow_tolerance, s.settings.threads}); !u) return u;
    if (Status g = s.use_gbuffer_layout(s.settings.compact_gbuffer && s.scene->fits_compact_gbuffer()); !g) return g;
    PartAnimation& a = s.animation;
    a.piece_of_part.assign(input.scene.parts.size(), -1);
    a.rest_translation.clear();
    std::unordered_map<std::string, int> piece_by_name;
    for (std::size_t k = 0; k < input.track.pieces.size(); ++k)
      piece_by_name.try_emplace(input.track.pieces[k].node, int(k));  // the first of a name wins
    for (std::size_t p = 0; p < input.scene.parts.size(); ++p) {
      const Part& part = input.scene.parts[p];
      a.rest_translation.push_back(part.centre_of_mass);
      if (auto it = piece_by_name.find(part.name); it != piece_by_name.end()) a.piece_of_part[p] = it->second;
    }
    a.scenery_count = input.scene.scenery.size();
    s.scenery_corners.clear();
    bool any = false;
    Vec3 lo, hi;
    for (const Scenery& scenery : input.scene.scenery)
      for (const Vec3& p : scenery.mesh.positions) {
        if (!is_finite(p)) continue;
        lo = any ? Vec3{std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)} : p;
        hi = any ? Vec3{std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)} : p;
        any = true;
      }
    if (any)
      for (int c = 0; c < 8; ++c)
        s.scenery_corners.push_back({c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z});
    s.track = input.track;
    s.lights = input.lights;
    s.loaded = true;
    return {};
  });
}

Result<FrameImage> Renderer::render(int frame, const Camera& camera) {
  FrameImage image;
  if (Status s = render_into(frame, camera, image); !s) return s.error();
  return image;
}

Status Renderer::render_into(int frame, const Camera& camera, FrameImage& image, const CameraMotion* motion) {
  return guard("", "rendering frame " + std::to_string(frame),
               [&] { return state_->render(frame, camera, image, motion); });
}

const std::vector<std::string>& Renderer::warnings() const { return state_->scene->warnings(); }
const std::string& Renderer::device_description() const { return state_->context->description(); }
int Renderer::samples() const { return state_->targets->samples_used; }
Shading Renderer::shading() const { return state_->forward() ? Shading::Forward : Shading::Deferred; }

}  // namespace shardkit::render
