#include "policies/neural/vector_math.h"

#include <algorithm>
#include <cstring>

#include "policies/neural/simd.h"

namespace locobench::policies::neural {
namespace {

// Written on whole vectors: GCC does not if-convert the clamp of a scalar loop without -ffast-math, so a scalar
// version stays scalar (measured: 2.5 µs for the Playground policy's 896 sigmoids, against 1 µs for libm).
[[gnu::always_inline]] inline void Exp(Vec8& x) {
  // Clamped so that n stays in [-126, 127] and 2^n is a normal float.
  x = x < -87.0f ? -87.0f : x;
  x = x > 88.0f ? 88.0f : x;
  // n = round(x / ln 2) by the 1.5·2^23 trick, which needs no rounding instruction.
  const float kRound = 12582912.0f;
  const Vec8 n = (x * 1.44269504088896341f + kRound) - kRound;
  // r = x − n ln 2, with ln 2 split so that n·0.693359375 is exact.
  const Vec8 r = (x - n * 0.693359375f) - n * -2.12194440e-4f;
  Vec8 p = r * 1.9875691500e-4f + 1.3981999507e-3f;
  p = p * r + 8.3334519073e-3f;
  p = p * r + 4.1665795894e-2f;
  p = p * r + 1.6666665459e-1f;
  p = p * r + 5.0000001201e-1f;
  const Vec8 e_r = p * (r * r) + r + 1.0f;
  const Vec8i exponent = (__builtin_convertvector(n, Vec8i) + 127) << 23;
  Vec8 two_n;
  std::memcpy(&two_n, &exponent, sizeof(two_n));
  x = e_r * two_n;
}

// Applies f (Vec8& → in place) to x[0, n), the tail through a padded vector.
template <typename F>
[[gnu::always_inline]] inline void Apply(const float* x, std::int64_t n, float* y, F f) {
  std::int64_t k = 0;
  for (; k + kVec8Lanes <= n; k += kVec8Lanes) {
    Vec8 v;
    std::memcpy(&v, x + k, sizeof(v));
    f(v);
    std::memcpy(y + k, &v, sizeof(v));
  }
  if (k < n) {
    const auto rest = static_cast<size_t>(n - k);
    Vec8 v = {};
    std::memcpy(&v, x + k, rest * sizeof(float));
    f(v);
    std::memcpy(y + k, &v, rest * sizeof(float));
  }
}

}  // namespace

LOCOBENCH_CPU_CLONES
void ExpArray(const float* x, std::int64_t n, float* y) {
  Apply(x, n, y, [](Vec8& v) { Exp(v); });
}

LOCOBENCH_CPU_CLONES
void SigmoidArray(const float* x, std::int64_t n, float* y) {
  Apply(x, n, y, [](Vec8& v) {
    Vec8 e = -v;
    Exp(e);
    v = 1.0f / (1.0f + e);
  });
}

LOCOBENCH_CPU_CLONES
void TanhArray(const float* x, std::int64_t n, float* y) {
  Apply(x, n, y, [](Vec8& v) {
    Vec8 e = v < 0.0f ? -2.0f * v : 2.0f * v;
    Exp(e);
    const Vec8 t = 1.0f - 2.0f / (e + 1.0f);
    v = v < 0.0f ? -t : t;
  });
}

LOCOBENCH_CPU_CLONES
void EluArray(const float* x, std::int64_t n, float alpha, float* y) {
  Apply(x, n, y, [alpha](Vec8& v) {
    Vec8 e = v;
    Exp(e);
    v = v >= 0.0f ? v : alpha * (e - 1.0f);
  });
}

}  // namespace locobench::policies::neural
