// floats_to_halves must give Imath::half's bits for every float, whichever path
// (F16C or portable) this CPU takes: EXR bytes may not depend on the machine.
#include "half_floats.h"

#include <Imath/half.h>
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <limits>
#include <vector>

namespace {

void expect_same_as_imath(const std::vector<float>& values) {
  std::vector<std::uint16_t> ours(values.size());
  shardkit::io::floats_to_halves(values.data(), values.size(), ours.data());
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::uint16_t expected = Imath::half(values[i]).bits();
    if (ours[i] != expected && mismatches++ < 5)
      ADD_FAILURE() << "float bits 0x" << std::hex << std::bit_cast<std::uint32_t>(values[i]) << ": 0x" << ours[i]
                    << " instead of 0x" << expected;
  }
  EXPECT_EQ(mismatches, 0u);
}

// Every half value, the exact midpoints between neighbours (the ties that round to
// even) and the floats one ulp either side of them, positive and negative.
TEST(HalfFloats, RoundingMatchesImathAtEveryHalfAndEveryTie) {
  std::vector<float> values;
  for (std::uint32_t bits = 0; bits < 0x7c00; ++bits) {  // finite non-negative halves
    Imath::half h, next;
    h.setBits(std::uint16_t(bits));
    next.setBits(std::uint16_t(bits + 1));
    const float a = float(h), mid = 0.5f * (a + float(next));
    for (float v : {a, mid, std::nextafter(mid, 0.0f), std::nextafter(mid, 1e30f)}) {
      values.push_back(v);
      values.push_back(-v);
    }
  }
  expect_same_as_imath(values);
}

TEST(HalfFloats, OverflowUnderflowAndInfinities) {
  const float inf = std::numeric_limits<float>::infinity();
  expect_same_as_imath({65504.0f, 65519.0f, 65520.0f, 1e6f, inf, -inf, -65520.0f, 1e-8f, -1e-8f, 2.98e-8f,
                        std::numeric_limits<float>::denorm_min(), std::numeric_limits<float>::min(), 0.0f, -0.0f});
}

TEST(HalfFloats, AStrideThroughAllFloatBitPatterns) {
  std::vector<float> values;
  for (std::uint64_t bits = 0; bits < (1ull << 32); bits += 4099) {
    const float v = std::bit_cast<float>(std::uint32_t(bits));
    if (v == v) values.push_back(v);  // NaN payloads are not compared
  }
  expect_same_as_imath(values);
}

}  // namespace
