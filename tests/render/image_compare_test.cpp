// Tests for compare_images and difference_image: exact numbers on small frames,
// background depth (+inf) against itself, and the error lines.
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "shardkit/render/image_compare.h"

namespace shardkit::render {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// 2x1: rgba, depth (second pixel background), id.
FrameImage base() {
  FrameImage im;
  im.width = 2;
  im.height = 1;
  im.rgba = {0.5f, 0.25f, 0, 1, 0, 0, 0, 0};
  im.depth = {3, kInf};
  im.id = {7, 0};
  return im;
}

const ChannelDiff* find(const std::vector<ChannelDiff>& diffs, const std::string& name) {
  for (const ChannelDiff& d : diffs) {
    if (d.channel == name) return &d;
  }
  return nullptr;
}

TEST(CompareImages, IdenticalImagesDifferNowhereIncludingInfiniteDepth) {
  auto r = compare_images(base(), base());
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->size(), 6u);  // R G B A Z id
  const char* order[] = {"R", "G", "B", "A", "Z", "id"};
  for (std::size_t i = 0; i < r->size(); ++i) {
    EXPECT_EQ((*r)[i].channel, order[i]);
    EXPECT_EQ((*r)[i].rmse, 0);
    EXPECT_EQ((*r)[i].max_abs, 0);
    EXPECT_EQ((*r)[i].differing_pixels, 0u);
  }
}

TEST(CompareImages, ExactNumbers) {
  FrameImage b = base();
  b.rgba[0] = 0.25f;  // R of pixel 0: differs by 0.25
  b.rgba[4] = 0.75f;  // R of pixel 1: differs by 0.75
  b.rgba[5] = 0.5f;   // G of pixel 1
  b.depth[0] = 4;     // Z: 1
  b.depth[1] = 10;    // background became geometry: infinite
  b.id[1] = 3;
  auto r = compare_images(base(), b);
  ASSERT_TRUE(r.ok()) << r.error().message;
  const ChannelDiff* red = find(*r, "R");
  ASSERT_TRUE(red);
  EXPECT_DOUBLE_EQ(red->rmse, std::sqrt((0.25 * 0.25 + 0.75 * 0.75) / 2));
  EXPECT_EQ(red->max_abs, 0.75);
  EXPECT_EQ(red->differing_pixels, 2u);
  EXPECT_DOUBLE_EQ(find(*r, "G")->rmse, std::sqrt(0.25 / 2));
  EXPECT_EQ(find(*r, "G")->differing_pixels, 1u);
  EXPECT_EQ(find(*r, "B")->differing_pixels, 0u);
  EXPECT_TRUE(std::isinf(find(*r, "Z")->max_abs));
  EXPECT_EQ(find(*r, "Z")->differing_pixels, 2u);
  EXPECT_EQ(find(*r, "id")->max_abs, 1);
  EXPECT_DOUBLE_EQ(find(*r, "id")->rmse, std::sqrt(0.5));
  EXPECT_EQ(find(*r, "id")->differing_pixels, 1u);
}

TEST(CompareImages, NormalsAndNan) {
  FrameImage a = base(), b = base();
  a.normal = {0, 0, 1, 0, 0, 0};
  b.normal = {0, 0.5f, 1, 0, 0, 0};
  a.rgba[2] = b.rgba[2] = std::nanf("");  // NaN against NaN: equal
  auto r = compare_images(a, b);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(find(*r, "B")->differing_pixels, 0u);
  EXPECT_EQ(find(*r, "N.Y")->max_abs, 0.5);
  EXPECT_EQ(find(*r, "N.Y")->differing_pixels, 1u);
  EXPECT_EQ(find(*r, "N.X")->differing_pixels, 0u);
  b.rgba[2] = 0;  // NaN against a number: infinite
  EXPECT_TRUE(std::isinf(find(*compare_images(a, b), "B")->max_abs));
}

TEST(CompareImages, Errors) {
  FrameImage small = base();
  small.height = 2;
  small.rgba.resize(16);
  small.depth.resize(4);
  small.id.resize(4);
  auto r = compare_images(base(), small);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::Input);
  EXPECT_EQ(r.error().message, "image sizes differ: 2x1 vs 2x2");
  FrameImage no_depth = base();
  no_depth.depth.clear();
  r = compare_images(base(), no_depth);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "channel Z is in the first image only");
  r = compare_images(no_depth, base());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "channel Z is in the second image only");
  FrameImage broken = base();
  broken.id.resize(5);
  r = compare_images(broken, base());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::Internal);
}

TEST(DifferenceImage, PerChannelAbsoluteDifferences) {
  FrameImage b = base();
  b.rgba[0] = 1;
  b.rgba[7] = 0.5f;
  b.depth[0] = 1;
  b.id[0] = 8;
  b.normal = {1, 0, 0, 0, 1, 0};  // only in b: left out
  b.frame = 9;
  const FrameImage d = difference_image(base(), b);
  EXPECT_EQ(d.width, 2);
  EXPECT_EQ(d.height, 1);
  EXPECT_EQ(d.rgba, (std::vector<float>{0.5f, 0, 0, 0, 0, 0, 0, 0.5f}));
  EXPECT_EQ(d.depth, (std::vector<float>{2, 0}));  // inf - inf -> 0
  EXPECT_EQ(d.id, (std::vector<std::uint32_t>{1, 0}));
  EXPECT_TRUE(d.normal.empty());
  EXPECT_EQ(d.frame, 0);  // a's
  FrameImage other = base();
  other.width = 1;
  other.height = 2;
  EXPECT_EQ(difference_image(base(), other).width, 0);
}

}  // namespace
}  // namespace shardkit::render
