// The vectorised activations against libm over dense sweeps, including the saturated ranges, lengths that are not a
// multiple of the vector width, and in-place use.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "policies/neural/vector_math.h"

namespace locobench::policies::neural {
namespace {

std::vector<float> Sweep(float lo, float hi, int count) {
  std::vector<float> x(static_cast<size_t>(count));
  for (int k = 0; k < count; ++k) x[static_cast<size_t>(k)] = lo + (hi - lo) * static_cast<float>(k) / static_cast<float>(count - 1);
  return x;
}

// Error in units of the last place of the float result.
double Ulps(float got, double expected) {
  const double ulp = std::nextafter(static_cast<float>(expected), std::numeric_limits<float>::infinity()) -
                     static_cast<float>(expected);
  return std::abs(got - expected) / ulp;
}

TEST(VectorMath, ExpWithinTwoUlpOnItsRange) {
  // 87.99, not 88: the sweep's own rounding would step past the clamp at 88.
  const std::vector<float> x = Sweep(-87.0f, 87.99f, 200'003);
  std::vector<float> y(x.size());
  ExpArray(x.data(), static_cast<std::int64_t>(x.size()), y.data());
  double worst = 0.0;
  for (size_t k = 0; k < x.size(); ++k) worst = std::max(worst, Ulps(y[k], std::exp(double{x[k]})));
  std::printf("exp: worst %.2f ulp over [-87, 87.99]\n", worst);
  EXPECT_LE(worst, 2.0);
}

TEST(VectorMath, ActivationsMatchLibm) {
  const std::vector<float> x = Sweep(-120.0f, 120.0f, 100'001);  // saturated tails included
  const auto n = static_cast<std::int64_t>(x.size());
  std::vector<float> sigmoid(x.size()), tanh(x.size()), elu(x.size());
  SigmoidArray(x.data(), n, sigmoid.data());
  TanhArray(x.data(), n, tanh.data());
  EluArray(x.data(), n, 0.7f, elu.data());
  double worst_sigmoid = 0.0, worst_tanh = 0.0, worst_elu = 0.0;
  for (size_t k = 0; k < x.size(); ++k) {
    const double v = x[k];
    worst_sigmoid = std::max(worst_sigmoid, std::abs(sigmoid[k] - 1.0 / (1.0 + std::exp(-v))));
    worst_tanh = std::max(worst_tanh, std::abs(tanh[k] - std::tanh(v)));
    worst_elu = std::max(worst_elu, std::abs(elu[k] - (v >= 0 ? v : 0.7 * std::expm1(v))) / std::max(1.0, std::abs(v)));
  }
  std::printf("absolute error: sigmoid %.2g, tanh %.2g, elu %.2g (relative above 1)\n", worst_sigmoid, worst_tanh,
              worst_elu);
  // A few float ulps near 1: the policies' agreement budget is 1e-5.
  EXPECT_LT(worst_sigmoid, 2e-7);
  EXPECT_LT(worst_tanh, 3e-7);
  EXPECT_LT(worst_elu, 2e-7);
  EXPECT_EQ(sigmoid.front(), sigmoid.front());  // no NaN at the clamped ends
  EXPECT_FLOAT_EQ(tanh.back(), 1.0f);
  EXPECT_FLOAT_EQ(tanh.front(), -1.0f);
  EXPECT_FLOAT_EQ(sigmoid.back(), 1.0f);
}

TEST(VectorMath, TailsAndInPlace) {
  for (int n : {0, 1, 7, 8, 9, 17}) {
    std::vector<float> x(static_cast<size_t>(n) + 1, 5.0f);  // the extra value must stay untouched
    for (int k = 0; k < n; ++k) x[static_cast<size_t>(k)] = 0.25f * static_cast<float>(k) - 1.0f;
    const std::vector<float> input = x;
    SigmoidArray(x.data(), n, x.data());
    for (int k = 0; k < n; ++k) {
      EXPECT_NEAR(x[static_cast<size_t>(k)], 1.0 / (1.0 + std::exp(-double{input[static_cast<size_t>(k)]})), 2e-7);
    }
    EXPECT_EQ(x.back(), 5.0f) << "n " << n;
  }
}

}  // namespace
}  // namespace locobench::policies::neural
