// The parts on the GPU, uploaded once: one vertex buffer and one index buffer for
// all parts, indices grouped by material so that a frame is one draw per material.
// Each vertex carries its part index; the parts' model matrices live in a buffer
// texture (unit 7), the only thing that changes from frame to frame. Scenery k
// is drawn as part parts.size() + k, whose model matrix is the identity.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "screen_tiles.h"
#include "shardkit/image.h"
#include "shardkit/model.h"
#include "shardkit/result.h"

namespace shardkit::render {

// What glNamedBufferStorage gets for a vector: exactly its bytes, or, for an empty
// vector, a little uninitialised storage (binding a buffer needs some). Never more
// bytes than the vector holds: GL copies `bytes` from `data`, and a size padded past
// a tiny mesh's vector made it read beyond the end (ASan: heap-buffer-overflow).
struct BufferData {
  std::ptrdiff_t bytes = 0;
  const void* data = nullptr;
};
inline constexpr std::ptrdiff_t kEmptyBufferBytes = 64;

template <class T>
BufferData buffer_data(const std::vector<T>& v) {
  if (v.empty()) return {kEmptyBufferBytes, nullptr};
  return {static_cast<std::ptrdiff_t>(v.size() * sizeof(T)), v.data()};
}

struct GpuMaterial {
  std::array<float, 4> base_color{1, 1, 1, 1};
  float metallic = 0, roughness = 1;
  unsigned texture = 0;  // GL name; 0 = no base colour texture
  bool double_sided = false;
  std::size_t first_index = 0, index_count = 0;  // into the index buffer
};

// The shadow casters: each part simplified within `tolerance` (world units; 0 = every
// triangle as drawn, see shadow_casters.h), the parts on `threads` threads (0 = every
// core), with the same result for any.
struct ShadowCasterSettings {
  float tolerance = 0;
  unsigned threads = 0;
};

class SceneGpu {
 public:
  SceneGpu() = default;
  ~SceneGpu();
  SceneGpu(const SceneGpu&) = delete;
  SceneGpu& operator=(const SceneGpu&) = delete;

  // textures[i] is scene.images[i] decoded, then each scenery's images in turn; a
  // missing or empty one leaves its materials untextured and adds a warning. Needs
  // a current GL context. The shadow casters are each part simplified as `casters`
  // says.
  Status upload(const PartsScene& scene, const std::vector<DecodedImage>& textures,
                ShadowCasterSettings casters = {});
  // Column-major float matrices, one per part, in part order, then one per scenery.
  void set_models(const std::vector<std::array<float, 16>>& models);
  void bind() const;  // the VAO and the model buffer
  void draw(const GpuMaterial& material) const;
  // The shadow map's casters, every part once (simplified, see upload): cullable =
  // of closed parts with single-sided materials (faces away from the light are
  // hidden behind the others there), or the rest, which must cast from both sides.
  void draw_shadow_casters(bool cullable) const;

  const std::vector<GpuMaterial>& materials() const { return materials_; }
  // Whether the compact G-buffer (RG32UI: a material index of 8 bits, an id of 24;
  // see kGeometryFragment) can hold this scene: no textured material, at most 256
  // materials, fewer than 2^24 - 1 parts and sceneries.
  bool fits_compact_gbuffer() const;
  static constexpr std::size_t kCompactMaterials = 256, kCompactIds = std::size_t(1) << 24;
  // Binds the materials' table (a buffer texture, two texels a material: base colour;
  // roughness, metallic) to texture unit `unit`, for the compact G-buffer's shading.
  void bind_material_table(unsigned unit) const;
  const std::vector<std::string>& warnings() const { return warnings_; }
  const ScreenGeometry& screen_geometry() const { return screen_geometry_; }  // a CPU copy
  std::size_t triangle_count() const { return index_count_ / 3; }
  std::size_t part_count() const { return part_count_; }  // parts and scenery

 private:
  void release();
  unsigned texture_for(int image, const std::vector<DecodedImage>& textures);

  unsigned vao_ = 0, vertices_ = 0, indices_ = 0, models_ = 0;
  unsigned models_texture_ = 0;  // models_ as a buffer texture, a matrix column a texel (unit 7)
  unsigned material_table_ = 0, material_table_texture_ = 0;  // see bind_material_table
  void upload_material_table();
  std::vector<unsigned> textures_;  // by image index, 0 = not uploaded
  std::vector<GpuMaterial> materials_;
  ScreenGeometry screen_geometry_;
  struct IndexRange {
    std::size_t first = 0, count = 0;
  };
  IndexRange shadow_culled_, shadow_open_;
  void draw_range(std::size_t first, std::size_t count) const;
  std::vector<std::string> warnings_;
  std::size_t index_count_ = 0, part_count_ = 0;
};

}  // namespace shardkit::render
