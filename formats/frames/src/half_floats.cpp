#include "half_floats.h"

#include <Imath/half.h>

// GCC only: clang 14 (the fuzz build) has no "f16c" for __builtin_cpu_supports.
#if (defined(__x86_64__) || defined(__i386__)) && !defined(__clang__)
#include <immintrin.h>
#define SHARDKIT_HAVE_F16C_PATH 1
#endif

namespace shardkit::io {
namespace {

void convert_portable(const float* in, std::size_t count, std::uint16_t* out) {
  for (std::size_t i = 0; i < count; ++i) out[i] = Imath::half(in[i]).bits();
}

#ifdef SHARDKIT_HAVE_F16C_PATH
// VCVTPS2PH with round-to-nearest-even: IEEE conversion, as Imath's is, so both
// paths give the same bits (NaNs stay NaNs; the frames carry none).
__attribute__((target("avx,f16c"))) void convert_f16c(const float* in, std::size_t count, std::uint16_t* out) {
  std::size_t i = 0;
  for (; i + 8 <= count; i += 8) {
    const __m128i h = _mm256_cvtps_ph(_mm256_loadu_ps(in + i), _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + i), h);
  }
  convert_portable(in + i, count - i, out + i);
}

bool has_f16c() {
  static const bool yes = __builtin_cpu_supports("avx") && __builtin_cpu_supports("f16c");
  return yes;
}
#endif

}  // namespace

void floats_to_halves(const float* in, std::size_t count, std::uint16_t* out) {
#ifdef SHARDKIT_HAVE_F16C_PATH
  if (has_f16c()) return convert_f16c(in, count, out);
#endif
  convert_portable(in, count, out);
}

}  // namespace shardkit::io
