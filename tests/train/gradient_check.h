// Central finite differences of a scalar function of a float32 parameter vector, for checking backpropagation, and
// random test matrices.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <vector>

#include "common/random.h"

namespace locobench::train::testing {

// Checks analytic[i] against (f(θ + h e_i) − f(θ − h e_i)) / 2h for the listed indices. float32 sums make the
// difference noisy (the step is kept small anyway, since ELU's second derivative jumps at 0):
// |analytic − numeric| ≤ abs_tol + rel_tol·max(|analytic|, |numeric|).
inline void ExpectGradientMatches(const std::function<double(const Eigen::VectorXf&)>& f, Eigen::VectorXf theta,
                                  const Eigen::VectorXf& analytic, const std::vector<int>& indices, float h = 1e-3f,
                                  double abs_tol = 2e-4, double rel_tol = 2e-2) {
  for (int i : indices) {
    const float saved = theta(i);
    theta(i) = saved + h;
    const double plus = f(theta);
    theta(i) = saved - h;
    const double minus = f(theta);
    theta(i) = saved;
    const double numeric = (plus - minus) / (2.0 * static_cast<double>(h));
    const double a = analytic(i);
    EXPECT_LE(std::abs(a - numeric), abs_tol + rel_tol * std::max(std::abs(a), std::abs(numeric)))
        << "parameter " << i << ": analytic " << a << ", finite difference " << numeric;
  }
}

// Every index of small vectors, else `count` indices spread evenly over [begin, end).
inline std::vector<int> SpreadIndices(int begin, int end, int count) {
  std::vector<int> out;
  const int n = end - begin;
  if (n <= count) {
    for (int i = begin; i < end; ++i) out.push_back(i);
    return out;
  }
  for (int k = 0; k < count; ++k) out.push_back(begin + static_cast<int>((static_cast<long long>(k) * n) / count));
  return out;
}

// rows × cols of U(−scale, scale) from rng: inputs, targets and perturbations for the tests.
inline Eigen::MatrixXf RandomMatrix(int rows, int cols, Rng* rng, double scale) {
  Eigen::MatrixXf m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = static_cast<float>(rng->Uniform(-scale, scale));
  return m;
}

}  // namespace locobench::train::testing
