#include "shaders.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <vector>

namespace shardkit::render {

// Vertex attributes: 0 position (part local), 1 normal (part local), 2 uv,
// 3 part index. The parts' model matrices live in a storage buffer so that one
// draw covers every part of a material.
const char* const kSurfaceVertex = R"(#version 450 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in uint a_part;
layout(std430, binding = 0) readonly buffer Models { mat4 u_models[]; };
uniform mat4 u_view_projection;
out vec3 v_world;
out vec3 v_normal;
out vec2 v_uv;
flat out uint v_id;
void main() {
  mat4 model = u_models[a_part];
  vec4 world = model * vec4(a_position, 1.0);
  v_world = world.xyz;
  v_normal = mat3(model) * a_normal;  // rigid transforms: no inverse transpose needed
  v_uv = a_uv;
  v_id = a_part + 1u;
  gl_Position = u_view_projection * world;
}
)";

// Cook-Torrance (GGX distribution, height-correlated Smith visibility, Schlick
// Fresnel) plus Lambert, as glTF's metallic-roughness appendix describes it.
// Light kinds: 0 directional, 1 point, 2 spot; u_light_radiance = colour * intensity.
const char* const kSurfaceFragment = R"(#version 450 core
#define MAX_LIGHTS 16
in vec3 v_world;
in vec3 v_normal;
in vec2 v_uv;
flat in uint v_id;
layout(location = 0) out vec4 o_color;
layout(location = 1) out vec4 o_normal_z;
layout(location = 2) out uint o_id;
layout(binding = 0) uniform sampler2D u_base_texture;
layout(binding = 1) uniform sampler2DShadow u_shadow_map;
uniform vec4 u_base_color;
uniform float u_metallic;
uniform float u_roughness;
uniform bool u_has_texture;
uniform vec3 u_eye;
uniform vec3 u_ambient;
uniform int u_light_count;
uniform int u_light_kind[MAX_LIGHTS];
uniform vec3 u_light_position[MAX_LIGHTS];
uniform vec3 u_light_direction[MAX_LIGHTS];  // the direction the light travels
uniform vec3 u_light_radiance[MAX_LIGHTS];
uniform float u_light_range[MAX_LIGHTS];     // 0 = infinite
uniform vec2 u_light_cone[MAX_LIGHTS];       // spot: angle scale, offset
uniform int u_shadow_light;                  // index of the shadowed light, -1 = none
uniform mat4 u_shadow_matrix;                // world -> shadow map [0,1]^3
uniform float u_shadow_texel;
uniform float u_shadow_bias;

const float PI = 3.14159265358979;

float shadow_factor(vec3 world, vec3 n, vec3 l) {
  // Normal offset against acne on surfaces nearly parallel to the light.
  float slope = 1.0 - clamp(dot(n, l), 0.0, 1.0);
  vec4 s = u_shadow_matrix * vec4(world + n * (u_shadow_bias * (0.5 + 2.0 * slope)), 1.0);
  if (s.z >= 1.0) return 1.0;
  // 3x3-texel PCF as four bilinear compare taps at half-texel offsets (the map
  // filters linearly): tent weights over the same footprint as nine point taps,
  // at less than half the sampling cost on llvmpipe.
  float h = 0.5 * u_shadow_texel;
  float lit = texture(u_shadow_map, vec3(s.xy + vec2(-h, -h), s.z)) +
              texture(u_shadow_map, vec3(s.xy + vec2(h, -h), s.z)) +
              texture(u_shadow_map, vec3(s.xy + vec2(-h, h), s.z)) +
              texture(u_shadow_map, vec3(s.xy + vec2(h, h), s.z));
  return lit * 0.25;
}

vec3 brdf(vec3 n, vec3 v, vec3 l, vec3 diffuse, vec3 f0, float alpha) {
  vec3 h = normalize(l + v);
  float nl = max(dot(n, l), 0.0);
  float nv = max(dot(n, v), 1e-4);
  float nh = max(dot(n, h), 0.0);
  float vh = max(dot(v, h), 0.0);
  float a2 = alpha * alpha;
  float d = nh * nh * (a2 - 1.0) + 1.0;
  float distribution = a2 / (PI * d * d);
  float vis_l = nv * sqrt(nl * nl * (1.0 - a2) + a2);
  float vis_v = nl * sqrt(nv * nv * (1.0 - a2) + a2);
  float visibility = vis_l + vis_v > 0.0 ? 0.5 / (vis_l + vis_v) : 0.0;
  vec3 fresnel = f0 + (1.0 - f0) * pow(1.0 - vh, 5.0);
  return ((1.0 - fresnel) * diffuse / PI + fresnel * distribution * visibility) * nl;
}

vec3 light_radiance(int i, vec3 world, out vec3 l) {
  if (u_light_kind[i] == 0) {
    l = -u_light_direction[i];
    return u_light_radiance[i];
  }
  vec3 to_light = u_light_position[i] - world;
  float dist2 = max(dot(to_light, to_light), 1e-8);
  l = to_light * inversesqrt(dist2);
  float falloff = 1.0 / dist2;
  if (u_light_range[i] > 0.0) {
    float r = dist2 / (u_light_range[i] * u_light_range[i]);
    falloff *= clamp(1.0 - r * r, 0.0, 1.0);
  }
  if (u_light_kind[i] == 2) {
    float cd = dot(u_light_direction[i], -l);
    float cone = clamp(cd * u_light_cone[i].x + u_light_cone[i].y, 0.0, 1.0);
    falloff *= cone * cone;
  }
  return u_light_radiance[i] * falloff;
}

void main() {
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;  // only double-sided materials reach here back facing
  vec4 base = u_base_color;
  if (u_has_texture) base *= texture(u_base_texture, v_uv);
  float metallic = clamp(u_metallic, 0.0, 1.0);
  float roughness = clamp(u_roughness, 0.03, 1.0);
  vec3 diffuse = base.rgb * (1.0 - metallic);
  vec3 f0 = mix(vec3(0.04), base.rgb, metallic);
  vec3 to_eye = u_eye - v_world;
  float distance = length(to_eye);
  vec3 v = to_eye / max(distance, 1e-20);
  vec3 color = u_ambient * (diffuse + f0);
  for (int i = 0; i < u_light_count; ++i) {
    vec3 l;
    vec3 radiance = light_radiance(i, v_world, l);
    if (dot(n, l) <= 0.0) continue;
    if (i == u_shadow_light) radiance *= shadow_factor(v_world, n, l);
    color += brdf(n, v, l, diffuse, f0, roughness * roughness) * radiance;
  }
  o_color = vec4(color, 1.0);  // opaque: premultiplied is the same
  o_normal_z = vec4(n, distance);
  o_id = v_id;
}
)";

const char* const kShadowVertex = R"(#version 450 core
layout(location = 0) in vec3 a_position;
layout(location = 3) in uint a_part;
layout(std430, binding = 0) readonly buffer Models { mat4 u_models[]; };
uniform mat4 u_view_projection;
void main() { gl_Position = u_view_projection * (u_models[a_part] * vec4(a_position, 1.0)); }
)";

const char* const kShadowFragment = R"(#version 450 core
void main() {}
)";

// One instance per particle: centre (world), size (the quad's side, world units),
// linear colour and alpha. The corner comes from gl_VertexID (triangle strip).
const char* const kParticleVertex = R"(#version 450 core
layout(location = 0) in vec3 a_centre;
layout(location = 1) in float a_size;
layout(location = 2) in vec3 a_color;
layout(location = 3) in float a_alpha;
uniform mat4 u_view_projection;
uniform vec3 u_right;
uniform vec3 u_up;
out vec2 v_corner;
out vec4 v_color;
void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1)) * 2.0 - 1.0;
  vec3 world = a_centre + (u_right * corner.x + u_up * corner.y) * (0.5 * a_size);
  v_corner = corner;
  v_color = vec4(a_color, clamp(a_alpha, 0.0, 1.0));
  gl_Position = u_view_projection * vec4(world, 1.0);
}
)";

// Soft round sprite: full opacity in the middle, smooth falloff to 0 at the edge.
// Output is premultiplied (blend ONE, ONE_MINUS_SRC_ALPHA).
const char* const kParticleFragment = R"(#version 450 core
in vec2 v_corner;
in vec4 v_color;
layout(location = 0) out vec4 o_color;
void main() {
  float r2 = dot(v_corner, v_corner);
  if (r2 >= 1.0) discard;
  float soft = 1.0 - smoothstep(0.5, 1.0, r2);
  float a = v_color.a * soft;
  o_color = vec4(v_color.rgb * a, a);
}
)";

const char* const kResolveVertex = R"(#version 450 core
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)";

// Colour: the mean of the samples (a box filter, like glBlitFramebuffer). Id: the
// one that covers the most samples of the pixel (background counts as id 0), ties
// going to the earlier sample in u_order (nearest the pixel centre first). Normal
// and Z: from the first such sample, so all three describe the same surface and
// foreground is never averaged with background.
// SAMPLES is #defined in front of this source (see build_resolve_program) so that
// the loops unroll and the votes stay in registers.
const char* const kResolveFragment = R"(
layout(binding = 0) uniform sampler2DMS u_color;
layout(binding = 1) uniform sampler2DMS u_normal_z;
layout(binding = 2) uniform usampler2DMS u_id;
uniform int u_order[SAMPLES];
layout(location = 0) out vec4 o_color;
layout(location = 1) out vec4 o_normal_z;
layout(location = 2) out uint o_id;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 sum = vec4(0.0);
  uint ids[SAMPLES];
  for (int i = 0; i < SAMPLES; ++i) {
    sum += texelFetch(u_color, p, i);
    ids[i] = texelFetch(u_id, p, u_order[i]).r;
  }
  o_color = sum * (1.0 / float(SAMPLES));
  int best = 0, best_votes = 0;
  for (int i = 0; i < SAMPLES; ++i) {
    int votes = 0;
    for (int j = 0; j < SAMPLES; ++j) votes += ids[j] == ids[i] ? 1 : 0;
    if (votes > best_votes) { best = i; best_votes = votes; }
  }
  uint id = ids[0];
  int pick = u_order[0];
  for (int i = 1; i < SAMPLES; ++i)
    if (i == best) { id = ids[i]; pick = u_order[i]; }
  o_id = id;
  // Background (id 0) has no normal or Z: its sample is never read (nor cleared).
  o_normal_z = id != 0u ? texelFetch(u_normal_z, p, pick) : vec4(0.0);
}
)";

namespace {

Result<GLuint> compile(GLenum kind, const char* source, const std::string& name) {
  GLuint shader = glCreateShader(kind);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == GL_TRUE) return shader;
  std::vector<char> log(1024, '\0');
  glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
  glDeleteShader(shader);
  std::string text(log.data());
  text = text.substr(0, text.find('\n'));
  return internal_error("OpenGL: shader " + name + " does not compile: " + text);
}

}  // namespace

Result<unsigned> build_program(const char* vertex, const char* fragment, const std::string& name) {
  Result<GLuint> vs = compile(GL_VERTEX_SHADER, vertex, name);
  if (!vs) return vs.error();
  Result<GLuint> fs = compile(GL_FRAGMENT_SHADER, fragment, name);
  if (!fs) {
    glDeleteShader(*vs);
    return fs.error();
  }
  GLuint program = glCreateProgram();
  glAttachShader(program, *vs);
  glAttachShader(program, *fs);
  glLinkProgram(program);
  glDeleteShader(*vs);
  glDeleteShader(*fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok == GL_TRUE) return program;
  std::vector<char> log(1024, '\0');
  glGetProgramInfoLog(program, static_cast<GLsizei>(log.size()), nullptr, log.data());
  glDeleteProgram(program);
  std::string text(log.data());
  return internal_error("OpenGL: program " + name + " does not link: " + text.substr(0, text.find('\n')));
}

Result<unsigned> build_resolve_program(int samples) {
  const std::string source = "#version 450 core\n#define SAMPLES " + std::to_string(samples) + "\n" + kResolveFragment;
  return build_program(kResolveVertex, source.c_str(), "resolve");
}

}  // namespace shardkit::render
