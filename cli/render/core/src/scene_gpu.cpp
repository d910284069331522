#include "scene_gpu.h"

#include "shadow_casters.h"
#include "shardkit/parallel.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <unordered_map>

namespace shardkit::render {
namespace {

struct Vertex {
  float position[3];
  float normal[3];
  float uv[2];
  std::uint32_t part;
};
static_assert(sizeof(Vertex) == 36);

// Corners that agree on position, normal and uv share one vertex: llvmpipe's vertex
// stage is single threaded, so fewer vertices is what makes big meshes fast.
struct CornerKey {
  std::uint32_t position;
  float normal[3];
  float uv[2];
  bool operator==(const CornerKey& o) const { return std::memcmp(this, &o, sizeof *this) == 0; }
};
static_assert(sizeof(CornerKey) == 24);

struct CornerHash {
  std::size_t operator()(const CornerKey& k) const {
    std::uint32_t words[6];
    std::memcpy(words, &k, sizeof words);
    std::size_t h = 1469598103934665603ull;
    for (std::uint32_t w : words) h = (h ^ w) * 1099511628211ull;
    return h;
  }
};

Vec3 face_normal(const Mesh& mesh, const std::array<std::uint32_t, 3>& t) {
  const Vec3 a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
  return normalized(cross(b - a, c - a));
}

struct Geometry {
  std::vector<Vertex> vertices;
  std::vector<std::size_t> first_vertex;  // of each part (then scenery), and the end
  std::vector<std::vector<std::uint32_t>> indices_by_material;
  std::size_t skipped = 0;  // triangles with an index out of range
};

bool valid_triangle(const Mesh& mesh, const std::array<std::uint32_t, 3>& t) {
  const std::size_t n = mesh.positions.size();
  return t[0] < n && t[1] < n && t[2] < n;
}

// The mesh's triangle_material indexes `materials` materials from `first_material`
// of the combined list (the parts', then each scenery's); out of range is the first.
void add_part(const Mesh& mesh, std::uint32_t part, std::size_t first_material, std::size_t materials, Geometry& g) {
  g.first_vertex.push_back(g.vertices.size());
  std::unordered_map<CornerKey, std::uint32_t, CornerHash> seen;
  seen.reserve(mesh.triangles.size() * 2);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    if (!valid_triangle(mesh, tri)) {
      ++g.skipped;
      continue;
    }
    std::size_t m = t < mesh.triangle_material.size() ? mesh.triangle_material[t] : 0;
    if (m >= materials) m = 0;
    m += first_material;
    const Vec3 flat = mesh.has_normals() ? Vec3{} : face_normal(mesh, tri);
    for (int c = 0; c < 3; ++c) {
      const std::size_t corner = t * 3 + c;
      const Vec3 p = mesh.positions[tri[c]];
      const Vec3 n = mesh.has_normals() ? mesh.corner_normals[corner] : flat;
      const Vec2 uv = mesh.has_uvs() ? mesh.corner_uvs[corner] : Vec2{};
      CornerKey key{tri[c], {float(n.x), float(n.y), float(n.z)}, {float(uv.x), float(uv.y)}};
      auto [it, inserted] = seen.try_emplace(key, static_cast<std::uint32_t>(g.vertices.size()));
      if (inserted)
        g.vertices.push_back({{float(p.x), float(p.y), float(p.z)}, {key.normal[0], key.normal[1], key.normal[2]},
                              {key.uv[0], key.uv[1]}, part});
      g.indices_by_material[m].push_back(it->second);
    }
  }
}

// The shadow casters, part by part: first the triangles whose faces away from the
// light may be culled (closed parts, single-sided materials), then the rest, each
// list simplified as `settings` says (see shadow_casters.h).
struct ShadowCasters {
  std::vector<std::uint32_t> cullable, open;
};

ShadowCasters shadow_casters(const Geometry& g, const std::vector<Material>& materials, const PartsScene& scene,
                             ShadowCasterSettings settings) {
  const std::size_t parts = g.first_vertex.size() - 1;
  // Lists 2p and 2p + 1: part p's cullable and open triangles.
  std::vector<std::vector<std::uint32_t>> lists(2 * parts);
  for (std::size_t m = 0; m < materials.size(); ++m)
    for (std::size_t i = 0; i + 2 < g.indices_by_material[m].size(); i += 3) {
      const std::uint32_t* t = &g.indices_by_material[m][i];
      // Scenery is open geometry (a floor quad): it casts from both sides.
      const std::uint32_t part = g.vertices[t[0]].part;
      const bool closed = !materials[m].double_sided && part < scene.parts.size() && scene.parts[part].closed;
      std::vector<std::uint32_t>& list = lists[2 * part + (closed ? 0 : 1)];
      list.insert(list.end(), t, t + 3);
    }
  // Each list simplified in its part's own vertices, in place.
  Parallel(settings.threads).for_each(lists.size(), [&](std::size_t k) {
    if (lists[k].empty()) return;
    const std::size_t first = g.first_vertex[k / 2], end = g.first_vertex[k / 2 + 1];
    std::vector<float> positions;
    positions.reserve((end - first) * 3);
    for (std::size_t v = first; v < end; ++v)
      positions.insert(positions.end(), g.vertices[v].position, g.vertices[v].position + 3);
    for (std::uint32_t& i : lists[k]) i -= std::uint32_t(first);
    lists[k] = simplified_casters(positions, lists[k], settings.tolerance);
    for (std::uint32_t& i : lists[k]) i += std::uint32_t(first);
  });
  ShadowCasters casters;
  for (std::size_t k = 0; k < lists.size(); ++k) {
    std::vector<std::uint32_t>& out = k % 2 == 0 ? casters.cullable : casters.open;
    out.insert(out.end(), lists[k].begin(), lists[k].end());
  }
  return casters;
}

ScreenGeometry cpu_copy(const std::vector<Vertex>& vertices, std::vector<std::uint32_t> indices) {
  ScreenGeometry g;
  g.positions.reserve(vertices.size());
  g.vertex_part.reserve(vertices.size());
  for (const Vertex& v : vertices) {
    g.positions.push_back({v.position[0], v.position[1], v.position[2]});
    g.vertex_part.push_back(v.part);
  }
  g.indices = std::move(indices);
  return g;
}

GpuMaterial to_gpu(const Material& m) {
  GpuMaterial g;
  for (int i = 0; i < 4; ++i) g.base_color[i] = static_cast<float>(m.base_color[i]);
  g.metallic = static_cast<float>(m.metallic);
  g.roughness = static_cast<float>(m.roughness);
  g.double_sided = m.double_sided;
  return g;
}

void set_attribute(GLuint vao, GLuint index, GLint size, std::size_t offset) {
  glEnableVertexArrayAttrib(vao, index);
  glVertexArrayAttribFormat(vao, index, size, GL_FLOAT, GL_FALSE, static_cast<GLuint>(offset));
  glVertexArrayAttribBinding(vao, index, 0);
}

}  // namespace

SceneGpu::~SceneGpu() { release(); }

void SceneGpu::release() {
  for (unsigned t : textures_)
    if (t != 0) glDeleteTextures(1, &t);
  textures_.clear();
  const GLuint buffers[] = {vertices_, indices_, models_, material_table_};
  glDeleteBuffers(4, buffers);
  if (vao_ != 0) glDeleteVertexArrays(1, &vao_);
  for (unsigned t : {models_texture_, material_table_texture_})
    if (t != 0) glDeleteTextures(1, &t);
  vao_ = vertices_ = indices_ = models_ = models_texture_ = material_table_ = material_table_texture_ = 0;
  materials_.clear();
  screen_geometry_ = {};
  warnings_.clear();
  index_count_ = part_count_ = 0;
  shadow_culled_ = shadow_open_ = {};
}

unsigned SceneGpu::texture_for(int image, const std::vector<DecodedImage>& textures) {
  if (image < 0) return 0;
  if (static_cast<std::size_t>(image) >= textures_.size()) {
    warnings_.push_back("a material names image " + std::to_string(image) + ", which the scene lacks: drawn untextured");
    return 0;
  }
  if (textures_[image] != 0) return textures_[image];
  const DecodedImage* img = static_cast<std::size_t>(image) < textures.size() ? &textures[image] : nullptr;
  const bool usable = img != nullptr && img->width > 0 && img->height > 0 &&
                      img->rgba.size() == std::size_t(img->width) * std::size_t(img->height) * 4;
  if (!usable) {
    warnings_.push_back("image " + std::to_string(image) + " was not decoded: drawn without its texture");
    return 0;
  }
  GLuint tex = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &tex);
  int levels = 1;
  for (int s = std::max(img->width, img->height); s > 1; s >>= 1) ++levels;
  // sRGB storage: the sampler returns linear values, as glTF's base colour needs.
  glTextureStorage2D(tex, levels, GL_SRGB8_ALPHA8, img->width, img->height);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // Row 0 (the image's top) goes to t = 0, which is glTF's uv v = 0: no flip.
  glTextureSubImage2D(tex, 0, 0, 0, img->width, img->height, GL_RGBA, GL_UNSIGNED_BYTE, img->rgba.data());
  glGenerateTextureMipmap(tex);
  glTextureParameteri(tex, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTextureParameteri(tex, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(tex, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTextureParameteri(tex, GL_TEXTURE_WRAP_T, GL_REPEAT);
  textures_[image] = tex;
  return tex;
}

Status SceneGpu::upload(const PartsScene& scene, const std::vector<DecodedImage>& textures,
                        ShadowCasterSettings caster_settings) {
  release();
  Geometry g;
  // The parts' materials, then each scenery's, its images numbered after the
  // parts' and the scenery's before it (the order of `textures`).
  std::vector<Material> materials = scene.materials;
  if (materials.empty()) materials.push_back(Material{});
  const std::size_t part_materials = materials.size();
  std::vector<std::size_t> scenery_first_material;
  int image_base = int(scene.images.size());
  for (const Scenery& scenery : scene.scenery) {
    scenery_first_material.push_back(materials.size());
    for (Material m : scenery.materials) {
      if (m.base_color_image >= 0) m.base_color_image += image_base;
      materials.push_back(m);
    }
    if (scenery.materials.empty()) materials.push_back(Material{});
    image_base += int(scenery.images.size());
  }
  g.indices_by_material.resize(materials.size());
  for (std::size_t p = 0; p < scene.parts.size(); ++p)
    add_part(scene.parts[p].mesh, std::uint32_t(p), 0, part_materials, g);
  // Scenery k draws as part parts + k with an identity model matrix: its id follows the parts'.
  for (std::size_t k = 0; k < scene.scenery.size(); ++k)
    add_part(scene.scenery[k].mesh, std::uint32_t(scene.parts.size() + k), scenery_first_material[k],
             std::max<std::size_t>(scene.scenery[k].materials.size(), 1), g);
  if (g.skipped > 0) warnings_.push_back(std::to_string(g.skipped) + " triangles with bad indices skipped");
  if (g.vertices.size() > 0xffffffffull) return input_error("render: too many vertices for 32-bit indices");

  textures_.assign(std::size_t(image_base), 0);
  std::vector<std::uint32_t> all;
  for (std::size_t m = 0; m < materials.size(); ++m) {
    GpuMaterial gm = to_gpu(materials[m]);
    gm.texture = texture_for(materials[m].base_color_image, textures);
    gm.first_index = all.size();
    gm.index_count = g.indices_by_material[m].size();
    all.insert(all.end(), g.indices_by_material[m].begin(), g.indices_by_material[m].end());
    materials_.push_back(gm);
  }
  index_count_ = all.size();
  part_count_ = scene.parts.size() + scene.scenery.size();
  g.first_vertex.push_back(g.vertices.size());
  const std::size_t drawn_indices = all.size();
  const ShadowCasters casters = shadow_casters(g, materials, scene, caster_settings);
  shadow_culled_ = {all.size(), casters.cullable.size()};
  all.insert(all.end(), casters.cullable.begin(), casters.cullable.end());
  shadow_open_ = {all.size(), casters.open.size()};
  all.insert(all.end(), casters.open.begin(), casters.open.end());
  screen_geometry_ = cpu_copy(g.vertices, std::vector<std::uint32_t>(all.begin(), all.begin() + drawn_indices));

  glCreateVertexArrays(1, &vao_);
  glCreateBuffers(1, &vertices_);
  glCreateBuffers(1, &indices_);
  glCreateBuffers(1, &models_);
  const BufferData vertex_data = buffer_data(g.vertices), index_data = buffer_data(all);
  glNamedBufferStorage(vertices_, vertex_data.bytes, vertex_data.data, 0);
  glNamedBufferStorage(indices_, index_data.bytes, index_data.data, 0);
  // No data is copied here, so a padded size reads nothing: empty buffers still need storage.
  glNamedBufferStorage(models_, std::max<GLsizeiptr>(GLsizeiptr(part_count_ * 64), kEmptyBufferBytes), nullptr,
                       GL_DYNAMIC_STORAGE_BIT);
  glCreateTextures(GL_TEXTURE_BUFFER, 1, &models_texture_);
  glTextureBuffer(models_texture_, GL_RGBA32F, models_);
  upload_material_table();
  glVertexArrayVertexBuffer(vao_, 0, vertices_, 0, sizeof(Vertex));
  glVertexArrayElementBuffer(vao_, indices_);
  set_attribute(vao_, 0, 3, offsetof(Vertex, position));
  set_attribute(vao_, 1, 3, offsetof(Vertex, normal));
  set_attribute(vao_, 2, 2, offsetof(Vertex, uv));
  glEnableVertexArrayAttrib(vao_, 3);
  glVertexArrayAttribIFormat(vao_, 3, 1, GL_UNSIGNED_INT, offsetof(Vertex, part));
  glVertexArrayAttribBinding(vao_, 3, 0);
  if (glGetError() != GL_NO_ERROR) return internal_error("OpenGL: uploading the parts failed (out of memory?)");
  return {};
}

// Two texels a material, in materials_'s order: base colour; roughness, metallic, 0, 0.
void SceneGpu::upload_material_table() {
  std::vector<float> table;
  for (const GpuMaterial& m : materials_) {
    table.insert(table.end(), m.base_color.begin(), m.base_color.end());
    table.insert(table.end(), {m.roughness, m.metallic, 0.0f, 0.0f});
  }
  glCreateBuffers(1, &material_table_);
  const BufferData data = buffer_data(table);
  glNamedBufferStorage(material_table_, data.bytes, data.data, 0);
  glCreateTextures(GL_TEXTURE_BUFFER, 1, &material_table_texture_);
  glTextureBuffer(material_table_texture_, GL_RGBA32F, material_table_);
}

bool SceneGpu::fits_compact_gbuffer() const {
  if (materials_.size() > kCompactMaterials || part_count_ + 1 >= kCompactIds) return false;
  return std::none_of(materials_.begin(), materials_.end(), [](const GpuMaterial& m) { return m.texture != 0; });
}

void SceneGpu::bind_material_table(unsigned unit) const { glBindTextureUnit(unit, material_table_texture_); }

void SceneGpu::set_models(const std::vector<std::array<float, 16>>& models) {
  if (models.empty() || models_ == 0) return;
  glNamedBufferSubData(models_, 0, GLsizeiptr(std::min(models.size(), part_count_) * 64), models.data());
}

void SceneGpu::bind() const {
  glBindVertexArray(vao_);
  glBindTextureUnit(7, models_texture_);
}

void SceneGpu::draw(const GpuMaterial& m) const { draw_range(m.first_index, m.index_count); }

void SceneGpu::draw_range(std::size_t first, std::size_t count) const {
  if (count == 0) return;
  glDrawElements(GL_TRIANGLES, GLsizei(count), GL_UNSIGNED_INT, reinterpret_cast<const void*>(first * sizeof(std::uint32_t)));
}

void SceneGpu::draw_shadow_casters(bool cullable) const {
  const IndexRange& r = cullable ? shadow_culled_ : shadow_open_;
  draw_range(r.first, r.count);
}

}  // namespace shardkit::render
