#include "shaders.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <vector>

namespace shardkit::render {

// Matrix i of a buffer texture of mat4s, a column a texel: how the parts' model
// matrices (per vertex) and the motion matrices (per pixel) are read. A buffer texture,
// not a storage buffer: llvmpipe (Mesa 22.3) loads from a storage buffer at an index
// that varies from lane to lane far more slowly than it fetches texels. Measured on the
// benchmark's torus at 1080p, one sample: its shadow pass 55 -> 22 ms, its G-buffer
// pass 70 -> 37, the resolve with motion vectors 60 -> 17. A string literal, so that the
// sources below take it in by concatenation.
#define SHARDKIT_GLSL_BUFFER_MATRIX                                                  \
  "mat4 buffer_matrix(samplerBuffer b, int i) {\n"                                  \
  "  return mat4(texelFetch(b, 4 * i), texelFetch(b, 4 * i + 1), texelFetch(b, 4 * i + 2),\n" \
  "              texelFetch(b, 4 * i + 3));\n"                                      \
  "}\n"

// Vertex attributes: 0 position (part local), 1 normal (part local), 2 uv,
// 3 part index. The parts' model matrices live in a buffer texture so that one
// draw covers every part of a material. FORWARD (#defined in front, with the
// #version) passes the world position on too, for the forward pass's lighting.
const char* const kSurfaceVertex = SHARDKIT_GLSL_BUFFER_MATRIX R"(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in uint a_part;
layout(binding = 7) uniform samplerBuffer u_models;  // a part's mat4, a column a texel
uniform mat4 u_view_projection;
out vec3 v_normal;
out vec2 v_uv;
flat out uint v_id;
#if FORWARD
out vec3 v_world;
#endif
void main() {
  mat4 model = buffer_matrix(u_models, int(a_part));
  vec4 world = model * vec4(a_position, 1.0);
#if FORWARD
  v_world = world.xyz;
#endif
  v_normal = mat3(model) * a_normal;  // rigid transforms: no inverse transpose needed
  v_uv = a_uv;
  v_id = a_part + 1u;
  gl_Position = u_view_projection * world;
}
)";

// What the geometry and the forward passes both read of a part's surface: its
// interpolated attributes, its material, and from them the shading normal and the
// base colour. TEXTURED is #defined (or not) in front of it: an untextured material
// must not pay for a texture lookup it would skip, since llvmpipe executes both sides
// of a branch.
const char* const kSurfaceMaterial = R"(
in vec3 v_normal;
in vec2 v_uv;
flat in uint v_id;
layout(binding = 0) uniform sampler2D u_base_texture;
uniform vec4 u_base_color;
uniform float u_metallic;
uniform float u_roughness;

// Flipped on back faces, which only double-sided materials show.
vec3 surface_normal() {
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  return n;
}

vec4 surface_base() {
  vec4 base = u_base_color;
#ifdef TEXTURED
  base *= texture(u_base_texture, v_uv);
#endif
  return base;
}
)";

// The geometry pass: what shading needs, per sample, into the G-buffer. It does no
// lighting because llvmpipe's multisampled fragment path makes every shader
// instruction several times dearer than its single-sampled one (measured: a GGX
// evaluation costs 14x more at 4x MSAA). Lighting runs afterwards, once per pixel,
// in the shading passes. kSurfaceMaterial comes in front of it.
//
// The G-buffer is one RGBA32UI texel a sample, packed here: x sqrt(base colour) as
// unorm8 RGBA, y the octahedral normal as two unorm16, z roughness and metallic as
// two unorm16, w the id (part index + 1). The same bits as the three attachments it
// replaced (RGBA8, RGBA16, R32UI), in one: llvmpipe's cost at 4x MSAA goes with the
// number of attachments a fragment writes and a sample read fetches, and with their
// bytes. So where no material is textured (COMPACT_GBUFFER, #defined 0 or 1 in
// front) it is one RG32UI texel: x the normal, y the material's index (8 bits) over
// the id (24 bits), and the shading passes look the material up (surface_material).
const char* const kGeometryFragment = R"(
#if COMPACT_GBUFFER
layout(location = 0) out uvec2 o_surface;
uniform uint u_material;  // its index in the scene's materials
#else
layout(location = 0) out uvec4 o_surface;
#endif

// Octahedral unit-vector encoding (Cigolle et al., "A Survey of Efficient
// Representations for Independent Unit Vectors", JCGT 2014).
vec2 octahedral(vec3 n) {
  n /= abs(n.x) + abs(n.y) + abs(n.z);
  vec2 folded = (1.0 - abs(n.yx)) * vec2(n.x >= 0.0 ? 1.0 : -1.0, n.y >= 0.0 ? 1.0 : -1.0);
  return (n.z >= 0.0 ? n.xy : folded) * 0.5 + 0.5;
}

void main() {
  vec3 n = surface_normal();
#if COMPACT_GBUFFER
  o_surface = uvec2(packUnorm2x16(octahedral(n)), (u_material << 24u) | v_id);
#else
  vec4 base = surface_base();
  // 8 bits of sqrt(colour) keep dark colours about as well as sRGB's 8 bits do
  // (steps of 1.7% at 0.2), at a fraction of what GL's sRGB encoding costs per
  // sample, and RGB10_A2's packing costs 15% more than RGBA8's here.
  o_surface.x = packUnorm4x8(vec4(sqrt(max(base.rgb, 0.0)), 1.0));
  o_surface.y = packUnorm2x16(octahedral(n));
  o_surface.z = packUnorm2x16(vec2(clamp(u_roughness, 0.0, 1.0), clamp(u_metallic, 0.0, 1.0)));
  o_surface.w = v_id;
#endif
}
)";

// The Vector AOV's arithmetic, for the lighting and the forward passes (with VECTORS):
// u_motion holds, per id, the transform from a world point now to clip space at the
// previous frame and at the next one (frame_motion.h). Pixels are counted x right and
// y up, as Blender's vector pass and Nuke's motion channels count them. u_viewport is
// declared in front of it.
const char* const kMotionVectors = R"(
#if VECTORS
)" SHARDKIT_GLSL_BUFFER_MATRIX R"(
layout(location = 3) out vec4 o_vector;
layout(binding = 6) uniform samplerBuffer u_motion;  // per id two mat4, a column a texel
uniform mat4 u_view_projection_now;  // world -> clip now, y up

// Pixels from the bottom-left corner (for clip.w > 0: a half with a point behind the
// camera is 0).
vec2 raster(vec4 clip) { return (clip.xy / clip.w * 0.5 + 0.5) * u_viewport; }

vec4 motion_vector(uint id, vec3 point) {
  vec4 world = vec4(point, 1.0);
  vec4 clip_now = u_view_projection_now * world;
  vec4 clip_before = buffer_matrix(u_motion, 2 * int(id)) * world;
  vec4 clip_after = buffer_matrix(u_motion, 2 * int(id) + 1) * world;
  vec2 now = raster(clip_now);
  vec2 before = clip_before.w > 1e-9 ? raster(clip_before) : now;
  vec2 after = clip_after.w > 1e-9 ? raster(clip_after) : now;
  return clip_now.w > 1e-9 ? vec4(now - before, after - now) : vec4(0.0);
}
#endif
)";

// The one-sample forward pass: the same surface as kGeometryFragment, lit where it
// is drawn, straight into the frame targets. In front of it: the lights' defines,
// kLightingCommon (shade_surface), kSurfaceMaterial, u_viewport and kMotionVectors.
const char* const kForwardFragment = R"(
in vec3 v_world;
layout(location = 0) out vec4 o_color;
layout(location = 1) out vec4 o_normal_z;
layout(location = 2) out uint o_id;
uniform vec3 u_forward;  // the unit viewing direction: Z = dot(world - eye, it)

void main() {
  vec3 n = surface_normal();
  vec4 base = surface_base();
  vec3 ray = v_world - u_eye;
  vec3 albedo = max(base.rgb, 0.0);
  o_color = vec4(shade_surface(albedo, max(clamp(u_roughness, 0.0, 1.0), 0.03), clamp(u_metallic, 0.0, 1.0), v_world,
                               n, ray), 1.0);
  o_normal_z = vec4(n, dot(ray, u_forward));
  o_id = v_id;
#if VECTORS
  o_vector = motion_vector(v_id, v_world);
#endif
}
)";

// Screen tiles for the shading pass, in clip coordinates (see screen_tiles.h).
const char* const kTileVertex = R"(#version 450 core
layout(location = 0) in vec2 a_position;
void main() { gl_Position = vec4(a_position, 0.0, 1.0); }
)";

// After the geometry pass, two passes turn the G-buffer into the single-sample frame,
// which is never cleared (llvmpipe clears whole targets only: Mesa clears a part of
// one as a draw of its own, one for each target):
//
// 1. kBackgroundFragment writes every target's background value over the rectangle
//    anything is drawn in: at one sample only where the G-buffer's depth (which is
//    the frame's depth there) shows no part, by the depth test.
// 2. kLightingFragment, over the screen tiles parts may cover, writes the pixels
//    where some sample shows a part: at one sample the depth test passes those only;
//    with more, the others are discarded. llvmpipe runs 8 pixels at a time and
//    executes both sides of every branch under a mask, so an `if` skips nothing; a
//    failed depth test or a discard of all 8 ends their shader, which skips the
//    groups of 8 that are all background. Measured single-threaded on the benchmark's
//    torus at 1080p against the resolve pass this replaced (which wrote the AOVs and
//    the background over the tiles, the lighting then overwriting the colour): 4x,
//    the shading passes 115 -> 97 ms; one sample, with the depth test, 93 -> 79.
//    Id is the one that covers the most samples (background counts as id 0), ties
//    going to the earlier sample in u_order (nearest the pixel centre first);
//    normal, Z, depth and vector come from the first such sample, so they all
//    describe the same surface and foreground is never averaged with background.
//    Surface a is the picked sample's (when it shows a part): the samples of the same
//    part with (nearly) the same normal. Surface b is the first other
//    sample that shows a part. Each is shaded once and weighted by the samples it
//    covers, background samples by the background colour: a box filter, like
//    glBlitFramebuffer's resolve. A pixel inside one surface is shaded once, as MSAA
//    does; a third surface in one pixel (where three meet) is counted to b.
// SAMPLES is #defined in front of these sources (see shading_head) so that
// the sample loops unroll and the votes stay in registers.
const char* const kShadingCommon = R"(
#if SAMPLES > 1
#define GBUFFER sampler2DMS
#define UGBUFFER usampler2DMS
#define FETCH(t, s) texelFetch(t, g_pixel, s)
#else
#define GBUFFER sampler2D
#define UGBUFFER usampler2D
#define FETCH(t, s) texelFetch(t, g_pixel, 0)
#endif
layout(binding = 2) uniform UGBUFFER g_surface;  // packed by kGeometryFragment
layout(binding = 3) uniform GBUFFER g_depth;
#if COMPACT_GBUFFER
#define SURFACE uvec2
layout(binding = 5) uniform samplerBuffer u_materials;  // per material: base colour; roughness, metallic
uint surface_id(SURFACE s) { return s.y & 0xffffffu; }
vec2 encoded_normal(SURFACE s) { return unpackUnorm2x16(s.x); }  // the octahedral normal, in [0,1]^2
// The material's sqrt(base colour), roughness and metallic, quantised as the wide
// G-buffer stores them (kGeometryFragment), so that both layouts give the same bits.
void surface_material(SURFACE s, out vec3 sqrt_base, out vec2 roughness_metallic) {
  int m = int(s.y >> 24u);
  vec4 base = texelFetch(u_materials, 2 * m);
  vec4 factors = texelFetch(u_materials, 2 * m + 1);
  sqrt_base = unpackUnorm4x8(packUnorm4x8(vec4(sqrt(max(base.rgb, 0.0)), 1.0))).rgb;
  roughness_metallic = unpackUnorm2x16(packUnorm2x16(vec2(clamp(factors.x, 0.0, 1.0), clamp(factors.y, 0.0, 1.0))));
}
#else
#define SURFACE uvec4
uint surface_id(SURFACE s) { return s.w; }
vec2 encoded_normal(SURFACE s) { return unpackUnorm2x16(s.y); }
void surface_material(SURFACE s, out vec3 sqrt_base, out vec2 roughness_metallic) {
  sqrt_base = unpackUnorm4x8(s.x).rgb;
  roughness_metallic = unpackUnorm2x16(s.z);
}
#endif
uniform int u_order[SAMPLES];
uniform vec2 u_sample_position[SAMPLES];  // in the pixel, window coordinates
uniform vec2 u_viewport;
// World-space view ray through framebuffer point q: u_forward + ndc.x * u_ray_x +
// ndc.y * u_ray_y, one unit long along the view direction.
uniform vec3 u_forward;
uniform vec3 u_ray_x;
uniform vec3 u_ray_y;
uniform vec2 u_depth_to_view;  // reversed depth d -> view depth: y / (d - x)
ivec2 g_pixel;
// Each sample's G-buffer texel and reversed depth, fetched once, and its id, in
// u_order. Later reads pick from these by a constant index in an unrolled loop
// (`if (k == best) ...`), never by a varying one, which llvmpipe would do lane by lane.
SURFACE g_surfaces[SAMPLES];
float g_depths[SAMPLES];
uint g_ids[SAMPLES];
bool g_any_part;

// One sample of the pixel: its index in the pattern, packed texel and reversed depth.
struct Sample {
  int index;
  SURFACE surface;
  float depth;
};

void fetch_ids() {
  g_pixel = ivec2(gl_FragCoord.xy);
  g_any_part = false;
  for (int k = 0; k < SAMPLES; ++k) {
    g_depths[k] = FETCH(g_depth, u_order[k]).r;
    g_surfaces[k] = SURFACE(FETCH(g_surface, u_order[k]));
    // Depth 0 (far, reversed) is where no part was drawn: the depth test (GREATER)
    // keeps nothing at 0, and the surface texel there is left from an earlier frame.
    g_ids[k] = g_depths[k] > 0.0 ? surface_id(g_surfaces[k]) : 0u;
    g_any_part = g_any_part || g_ids[k] != 0u;
  }
}

Sample sample_at(int k) { return Sample(u_order[k], g_surfaces[k], g_depths[k]); }

// The sample that gives the pixel its id, and that id.
Sample picked_sample(out uint picked) {
  int best = 0, best_votes = 0;
  for (int k = 0; k < SAMPLES; ++k) {
    int votes = 0;
    for (int j = 0; j < SAMPLES; ++j) votes += g_ids[j] == g_ids[k] ? 1 : 0;
    if (votes > best_votes) { best = k; best_votes = votes; }
  }
  picked = g_ids[0];
  Sample pick = sample_at(0);
  for (int k = 1; k < SAMPLES; ++k)
    if (k == best) { picked = g_ids[k]; pick = sample_at(k); }
  return pick;
}

// The view ray through sample s, with a view-direction component of 1.
vec3 view_ray(int s) {
  vec2 ndc = (vec2(g_pixel) + u_sample_position[s]) / u_viewport * 2.0 - 1.0;
  return u_forward + ndc.x * u_ray_x + ndc.y * u_ray_y;
}

// A sample's view depth, from its reversed depth (see reversed_depth_projection).
float view_depth(Sample s) { return u_depth_to_view.y / (s.depth - u_depth_to_view.x); }

// The inverse of the geometry pass's octahedral().
vec3 normal_of(Sample s) {
  vec2 e = encoded_normal(s.surface) * 2.0 - 1.0;
  vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
  float fold = max(-n.z, 0.0);
  n.xy += vec2(n.x >= 0.0 ? -fold : fold, n.y >= 0.0 ? -fold : fold);
  return normalize(n);
}
)";

// What the frame targets hold where no part is: the background colour, normal 0 and
// Z +inf, id 0, vector 0, and depth 0 (far, reversed: the tile's own z). Drawn where
// the forward pass or the shading passes draw: one draw for every target, where
// clearing a part of them takes a draw for each (see above).
const char* const kBackgroundFragment = R"(
layout(location = 0) out vec4 o_color;
layout(location = 1) out vec4 o_normal_z;
layout(location = 2) out uint o_id;
#if VECTORS
layout(location = 3) out vec4 o_vector;
#endif
uniform vec4 u_background;  // premultiplied
void main() {
  o_color = u_background;
  o_normal_z = vec4(0.0, 0.0, 0.0, uintBitsToFloat(0x7f800000u));
  o_id = 0u;
#if VECTORS
  o_vector = vec4(0.0);
#endif
}
)";

// What both ways of lighting share: the lights, the shadow map and the BRDF.
const char* const kLightingCommon = R"(
#define MAX_LIGHTS 16
layout(binding = 1) uniform sampler2DShadow u_shadow_map;
uniform vec4 u_background;  // premultiplied
uniform vec3 u_eye;
uniform vec3 u_ambient;
uniform vec3 u_light_position[MAX_LIGHTS];
uniform vec3 u_light_direction[MAX_LIGHTS];  // the direction the light travels
uniform vec3 u_light_radiance[MAX_LIGHTS];
uniform float u_light_range[MAX_LIGHTS];     // 0 = infinite
uniform vec2 u_light_cone[MAX_LIGHTS];       // spot: angle scale, offset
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

vec3 light_radiance(int kind, int i, vec3 world, out vec3 l) {
  if (kind == 0) {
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
  if (kind == 2) {
    float cd = dot(u_light_direction[i], -l);
    float cone = clamp(cd * u_light_cone[i].x + u_light_cone[i].y, 0.0, 1.0);
    falloff *= cone * cone;
  }
  return u_light_radiance[i] * falloff;
}

// Cook-Torrance (GGX distribution, height-correlated Smith visibility, Schlick
// Fresnel) plus Lambert, as glTF's metallic-roughness appendix gives it. Light
// kinds: 0 directional, 1 point, 2 spot; u_light_radiance = colour * intensity.
// `ray` runs from the eye through the point, any length.
vec3 shade_surface(vec3 base, float roughness, float metallic, vec3 world, vec3 n, vec3 ray) {
  vec3 v = -normalize(ray);
  vec3 diffuse = base * (1.0 - metallic);
  vec3 f0 = mix(vec3(0.04), base, metallic);
  vec3 color = u_ambient * (diffuse + f0);
  // SHADOW_LIGHT and ALL_LIGHTS, one LIGHT(index, kind) per light, are written in
  // front of this source (see build_lighting_program): with literal kinds each light
  // keeps only the code of its kind, where uniform kinds would run every kind's code
  // for every light.
#if SHADOW_LIGHT >= 0
  float shadow = shadow_factor(world, n, -u_light_direction[SHADOW_LIGHT]);
#else
  float shadow = 1.0;
#endif
#define LIGHT(i, kind)                                                                  \
  {                                                                                     \
    vec3 l;                                                                             \
    vec3 radiance = light_radiance(kind, i, world, l) * (i == SHADOW_LIGHT ? shadow : 1.0); \
    color += brdf(n, v, l, diffuse, f0, roughness * roughness) * radiance;              \
  }
  ALL_LIGHTS
  return color;
}
)";

// The shading, per pixel over the tiles parts may cover (see above): the AOVs of the
// picked sample and the lit colour. With VECTORS (the Vector AOV), also the screen
// motion of the surface point the picked sample sees (kMotionVectors comes in front).
const char* const kLightingFragment = R"(
layout(location = 0) out vec4 o_color;
layout(location = 1) out vec4 o_normal_z;
layout(location = 2) out uint o_id;

vec3 shade(Sample s) {
  vec3 base;
  vec2 material;  // roughness, metallic
  surface_material(s.surface, base, material);
  vec3 ray = view_ray(s.index);
  return shade_surface(base * base, max(material.x, 0.03), material.y, u_eye + ray * view_depth(s), normal_of(s),
                       ray);
}

// Id, normal + Z, depth and vector of the picked sample; the background's values
// where the background has the most samples.
void write_aovs(uint picked, Sample pick) {
  const float infinity = uintBitsToFloat(0x7f800000u);
  bool part = picked != 0u;
  o_id = picked;
  // Z is depth along the viewing axis (camera-space z), as compositors take it.
  o_normal_z = part ? vec4(normal_of(pick), view_depth(pick)) : vec4(0.0, 0.0, 0.0, infinity);
#if SAMPLES > 1
  gl_FragDepth = part ? pick.depth : 0.0;  // reversed: 0 is far
#endif
#if VECTORS
  o_vector = part ? motion_vector(picked, u_eye + view_ray(pick.index) * view_depth(pick)) : vec4(0.0);
#endif
}

void main() {
  fetch_ids();
#if SAMPLES > 1
  if (!g_any_part) discard;  // the background pass wrote it
#endif
  uint picked;
  Sample pick = picked_sample(picked);
  write_aovs(picked, pick);
  vec2 normal = encoded_normal(pick.surface);
  int count_a = 0, count_background = 0;
  Sample b = pick;
  bool found_b = false;
  for (int k = 0; k < SAMPLES; ++k) {
    bool background = g_ids[k] == 0u;
    // Encoded normals within 0.01 of each other: two degrees apart at most. A
    // smooth surface's triangles meet at smaller angles than that at 1080p.
    vec2 d = abs(encoded_normal(g_surfaces[k]) - normal);
    bool same = !background && picked != 0u && g_ids[k] == picked && max(d.x, d.y) < 0.01;
    count_background += background ? 1 : 0;
    count_a += same ? 1 : 0;
    if (!background && !same && !found_b) { b = sample_at(k); found_b = true; }
  }
  int count_b = SAMPLES - count_a - count_background;
  // The first shading is a's, or b's where a is the background. Loops do branch:
  // the second turn runs only where some pixel of the 8 has two surfaces.
  vec4 color = float(count_background) * u_background;
  int surfaces = (count_a > 0 && count_b > 0) ? 2 : 1;
  for (int k = 0; k < surfaces; ++k) {
    bool second = k == 1 || count_a == 0;
    color += float(second ? count_b : count_a) * vec4(shade(second ? b : pick), 1.0);  // opaque
  }
  o_color = color * (1.0 / float(SAMPLES));
}
)";

const char* const kShadowVertex = "#version 450 core\n" SHARDKIT_GLSL_BUFFER_MATRIX R"(
layout(location = 0) in vec3 a_position;
layout(location = 3) in uint a_part;
layout(binding = 7) uniform samplerBuffer u_models;
uniform mat4 u_view_projection;
void main() { gl_Position = u_view_projection * (buffer_matrix(u_models, int(a_part)) * vec4(a_position, 1.0)); }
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
layout(location = 4) in vec4 a_vector;
uniform mat4 u_view_projection;
uniform vec3 u_right;
uniform vec3 u_up;
out vec2 v_corner;
out vec4 v_color;
flat out vec4 v_vector;
void main() {
  v_vector = a_vector;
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

// The particles' motion into the Vector AOV where a sprite is at least half opaque,
// Blender's pass alpha threshold: drawn back to front, the nearest such particle's
// vector is the one left. The same sprite shape as kParticleFragment.
const char* const kParticleVectorFragment = R"(#version 450 core
in vec2 v_corner;
in vec4 v_color;
flat in vec4 v_vector;
layout(location = 3) out vec4 o_vector;
void main() {
  float r2 = dot(v_corner, v_corner);
  if (r2 >= 1.0) discard;
  float soft = 1.0 - smoothstep(0.5, 1.0, r2);
  if (v_color.a * soft < 0.5) discard;
  o_vector = v_vector;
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

Result<unsigned> build_geometry_program(bool textured, bool compact) {
  const std::string source = std::string("#version 450 core\n") + (textured ? "#define TEXTURED 1\n" : "") +
                             "#define COMPACT_GBUFFER " + (compact ? "1" : "0") + "\n" + kSurfaceMaterial +
                             kGeometryFragment;
  const std::string vertex = std::string("#version 450 core\n#define FORWARD 0\n") + kSurfaceVertex;
  return build_program(vertex.c_str(), source.c_str(), textured ? "geometry (textured)" : "geometry");
}

namespace {

std::string shading_head(int samples, bool compact) {
  return "#version 450 core\n#define SAMPLES " + std::to_string(samples) + "\n#define COMPACT_GBUFFER " +
         (compact ? "1" : "0") + "\n" + kShadingCommon;
}

}  // namespace

Result<unsigned> build_background_program(bool vectors) {
  const std::string source = std::string("#version 450 core\n#define VECTORS ") + (vectors ? "1" : "0") + "\n" +
                             kBackgroundFragment;
  return build_program(kTileVertex, source.c_str(), "background");
}

namespace {

std::string light_defines(const std::vector<int>& light_kinds, int shadow_light) {
  std::string lights;
  for (std::size_t i = 0; i < light_kinds.size(); ++i)
    lights += " LIGHT(" + std::to_string(i) + ", " + std::to_string(light_kinds[i]) + ")";
  return "#define SHADOW_LIGHT " + std::to_string(shadow_light) + "\n#define ALL_LIGHTS" + lights + "\n";
}

}  // namespace

Result<unsigned> build_lighting_program(int samples, bool compact, bool vectors, const std::vector<int>& light_kinds,
                                        int shadow_light) {
  const std::string source = shading_head(samples, compact) + "#define VECTORS " + (vectors ? "1" : "0") + "\n" +
                             kMotionVectors + light_defines(light_kinds, shadow_light) + kLightingCommon +
                             kLightingFragment;
  return build_program(kTileVertex, source.c_str(), "lighting");
}

Result<unsigned> build_forward_program(bool textured, bool vectors, const std::vector<int>& light_kinds,
                                       int shadow_light) {
  const std::string head = std::string("#version 450 core\n") + (textured ? "#define TEXTURED 1\n" : "") +
                           "#define VECTORS " + (vectors ? "1" : "0") + "\n";
  const std::string source = head + light_defines(light_kinds, shadow_light) + kLightingCommon + kSurfaceMaterial +
                             "uniform vec2 u_viewport;  // pixels\n" + kMotionVectors + kForwardFragment;
  const std::string vertex = std::string("#version 450 core\n#define FORWARD 1\n") + kSurfaceVertex;
  return build_program(vertex.c_str(), source.c_str(), textured ? "forward (textured)" : "forward");
}

}  // namespace shardkit::render
