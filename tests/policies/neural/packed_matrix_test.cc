// PackedMatrix against a plain float64 product: every panel width (64, 32, 16), padded and exact column counts, both
// input layouts (row-major B and Gemm's transposed B), several rows, with and without bias.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "policies/neural/packed_matrix.h"

namespace locobench::policies::neural {
namespace {

struct Case {
  std::int64_t m, k, n;
  bool transposed, bias;
};

TEST(PackedMatrix, MatchesADoubleProduct) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  // n covers 64-, 32- and 16-wide panels, padding (1, 12, 24, 100) and more than one panel; k covers 1, odd, and the
  // remainder of the eight-way split of narrow panels.
  for (const Case c : {Case{1, 48, 512, false, true}, Case{1, 512, 256, true, true}, Case{1, 128, 24, true, false},
                       Case{3, 7, 100, false, true}, Case{2, 1, 1, true, true}, Case{1, 150, 12, false, false},
                       Case{4, 33, 80, true, false}, Case{1, 9, 16, false, true}}) {
    SCOPED_TRACE(testing::Message() << "m " << c.m << " k " << c.k << " n " << c.n << (c.transposed ? " transposed" : ""));
    std::vector<float> a(static_cast<size_t>(c.m * c.k)), b(static_cast<size_t>(c.k * c.n)), bias(static_cast<size_t>(c.n));
    for (float& v : a) v = u(rng);
    for (float& v : b) v = u(rng);
    for (float& v : bias) v = u(rng);
    // Element (k, n) of B: b[k·N + n] stored row-major, or b[n·K + k] stored transposed (N × K).
    auto element = [&](std::int64_t kk, std::int64_t nn) {
      return c.transposed ? b[static_cast<size_t>(nn * c.k + kk)] : b[static_cast<size_t>(kk * c.n + nn)];
    };
    const PackedMatrix packed = c.transposed ? PackedMatrix(b.data(), c.k, c.n, 1, c.k)
                                             : PackedMatrix(b.data(), c.k, c.n, c.n, 1);
    EXPECT_EQ(packed.k(), c.k);
    EXPECT_EQ(packed.n(), c.n);
    // y is filled with NaN first: every output must be written, and nothing past N.
    std::vector<float> y(static_cast<size_t>(c.m * c.n + 1), std::nanf(""));
    packed.Multiply(a.data(), c.m, c.bias ? bias.data() : nullptr, y.data());
    double worst = 0.0;
    for (std::int64_t r = 0; r < c.m; ++r) {
      for (std::int64_t j = 0; j < c.n; ++j) {
        double expected = c.bias ? bias[static_cast<size_t>(j)] : 0.0;
        for (std::int64_t kk = 0; kk < c.k; ++kk) expected += double{a[static_cast<size_t>(r * c.k + kk)]} * element(kk, j);
        const double got = y[static_cast<size_t>(r * c.n + j)];
        ASSERT_FALSE(std::isnan(got)) << "row " << r << " column " << j << " not written";
        worst = std::max(worst, std::abs(got - expected));
      }
    }
    // float32 sums of up to 512 products of magnitude ≤ 1: a few 1e-6.
    EXPECT_LT(worst, 1e-5 * std::sqrt(static_cast<double>(c.k)));
    EXPECT_TRUE(std::isnan(y.back())) << "wrote past the end";
  }
}

TEST(PackedMatrix, IsDeterministic) {
  std::vector<float> a(300), b(300 * 70);
  for (size_t i = 0; i < a.size(); ++i) a[i] = std::sin(0.1f * static_cast<float>(i));
  for (size_t i = 0; i < b.size(); ++i) b[i] = std::cos(0.01f * static_cast<float>(i));
  const PackedMatrix packed(b.data(), 300, 70, 70, 1);
  std::vector<float> y1(70), y2(70);
  packed.Multiply(a.data(), 1, nullptr, y1.data());
  packed.Multiply(a.data(), 1, nullptr, y2.data());
  EXPECT_EQ(y1, y2);
}

}  // namespace
}  // namespace locobench::policies::neural
