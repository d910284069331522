// The sizes SceneGpu::upload hands glNamedBufferStorage. GL copies that many bytes
// from the pointer, so a size larger than the vector reads past its end; ASan saw
// that for a 2-triangle OFF (6 indices = 24 bytes, given as 64).
#include "scene_gpu.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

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

}  // namespace
}  // namespace shardkit::render
