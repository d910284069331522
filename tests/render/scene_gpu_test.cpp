// The sizes SceneGpu::upload hands glNamedBufferStorage: GL copies that many bytes
// from the pointer, so a size larger than the vector reads past its end; ASan saw
// that for a 2-triangle OFF (6 indices = 24 bytes, given as 64). And which G-buffer a
// scene fits.
#include "scene_gpu.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "render_test_util.h"

namespace shardkit::render {
namespace {

template <class T>
void expect_within(const std::vector<T>& v) {
  const BufferData d = buffer_data(v);
  EXPECT_GT(d.bytes, 0) << "a buffer needs some storage to be bound";
  if (d.data == nullptr) return;
  EXPECT_EQ(d.data, static_cast<const void*>(v.data()));
  EXPECT_LE(d.bytes, static_cast<std::ptrdiff_t>(v.size() * sizeof(T))) << v.size() << " elements";
}

TEST(SceneGpuBuffers, NeverMoreBytesThanTheVectorHolds) {
  for (std::size_t n : {1, 2, 6, 15, 16, 17, 1000}) expect_within(std::vector<std::uint32_t>(n));
  expect_within(std::vector<std::array<float, 9>>(1));
}

TEST(SceneGpuBuffers, AnEmptyVectorGetsStorageButNoData) {
  const BufferData d = buffer_data(std::vector<std::uint32_t>{});
  EXPECT_EQ(d.data, nullptr);
  EXPECT_EQ(d.bytes, kEmptyBufferBytes);
}

// The compact G-buffer holds a material index of 8 bits and no texture colour: a scene
// with a textured material or more than 256 materials takes the wide one.
PartsScene scene_with_materials(std::size_t count) {
  PartsScene scene;
  Part part;
  part.mesh = shardkit::test::cube_mesh({0, 0, 0}, {1, 1, 1});
  scene.parts.push_back(part);
  scene.materials.assign(count, Material{});
  return scene;
}

TEST(SceneGpuLayout, TexturesAndMoreThan256MaterialsNeedTheWideGBuffer) {
  auto renderer = test::make_renderer(test::square(16, 1));  // a current GL context
  ASSERT_TRUE(renderer);
  SceneGpu scene;
  ASSERT_TRUE(scene.upload(scene_with_materials(256), {}).ok());
  EXPECT_TRUE(scene.fits_compact_gbuffer());
  ASSERT_TRUE(scene.upload(scene_with_materials(257), {}).ok());
  EXPECT_FALSE(scene.fits_compact_gbuffer());
  PartsScene textured = scene_with_materials(1);
  textured.materials[0].base_color_image = 0;
  textured.images.push_back({});
  const DecodedImage texel{.width = 1, .height = 1, .rgba = {255, 255, 255, 255}};
  ASSERT_TRUE(scene.upload(textured, {texel}).ok());
  EXPECT_FALSE(scene.fits_compact_gbuffer());
}

}  // namespace
}  // namespace shardkit::render
