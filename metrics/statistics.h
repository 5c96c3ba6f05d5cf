// Pure statistics over samples of one metric (google/benchmark's statistics.cc style: plain functions of vectors).
// Callers pass finite values only (aggregate.h drops missing ones first); an empty input is an internal error.
#pragma once

#include <vector>

namespace locobench::metrics {

double Mean(const std::vector<double>& x);
// Sample standard deviation, divisor n − 1 (Bessel). Needs n ≥ 2.
double SampleStd(const std::vector<double>& x);
// Middle value, or mean of the two middle values for even n.
double Median(std::vector<double> x);

// 97.5 % quantile of Student's t distribution with df degrees of freedom (df ≥ 1): tabulated for df ≤ 30, then the
// Cornish–Fisher expansion around the normal quantile (error < 1e-4 there).
double StudentT975(int df);

struct Interval {
  double lower = 0.0;
  double upper = 0.0;
};

// Two-sided 95 % t-interval for the mean: mean ± t(0.975, n−1) · s / sqrt(n). Needs n ≥ 2. Chosen over a bootstrap
// because it is closed-form (no random generator to seed) and episodes per cell are few (3–10 seeds), where a
// percentile bootstrap under-covers.
Interval MeanInterval95(const std::vector<double>& x);

inline constexpr double kZ975 = 1.959963984540054;  // standard normal 97.5 % quantile

// Wilson score interval for a binomial proportion (successes of n, n ≥ 1) at normal quantile z:
//   centre = (p̂ + z²/2n) / (1 + z²/n),  half = z sqrt(p̂(1 − p̂)/n + z²/4n²) / (1 + z²/n).
// Stays inside [0, 1] and is informative at p̂ = 0 or 1, unlike the Wald interval.
Interval WilsonInterval(int successes, int n, double z = kZ975);

// Exact McNemar test for paired binary outcomes (e.g. success of one seed under two policies): of the discordant
// pairs, `b` changed one way and `c` the other; under no change each discordant pair goes either way with
// probability 1/2, so the two-sided p-value is min(1, 2 · P(X ≤ min(b, c))), X ~ Binomial(b + c, 1/2). Concordant
// pairs carry no information about the difference and do not enter. b + c = 0 gives 1. Exact rather than the χ²
// approximation because cells hold few pairs (3–20 seeds), where the approximation is poor.
double McNemarExactPValue(int b, int c);

}  // namespace locobench::metrics
