#include "metrics/statistics.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "common/error.h"

namespace locobench::metrics {

double Mean(const std::vector<double>& x) {
  LOCO_DEMAND(!x.empty(), "Mean of no values");
  double sum = 0.0;
  for (double v : x) sum += v;
  return sum / static_cast<double>(x.size());
}

double SampleStd(const std::vector<double>& x) {
  LOCO_DEMAND(x.size() >= 2, "SampleStd needs two values");
  const double m = Mean(x);
  double ss = 0.0;
  for (double v : x) ss += (v - m) * (v - m);
  return std::sqrt(ss / static_cast<double>(x.size() - 1));
}

double Median(std::vector<double> x) {
  LOCO_DEMAND(!x.empty(), "Median of no values");
  std::sort(x.begin(), x.end());
  const size_t n = x.size();
  return n % 2 == 1 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

double StudentT975(int df) {
  LOCO_DEMAND(df >= 1, "StudentT975 needs df >= 1");
  static constexpr std::array<double, 30> kTable{
      12.7062, 4.3027, 3.1824, 2.7764, 2.5706, 2.4469, 2.3646, 2.3060, 2.2622, 2.2281,
      2.2010,  2.1788, 2.1604, 2.1448, 2.1314, 2.1199, 2.1098, 2.1009, 2.0930, 2.0860,
      2.0796,  2.0739, 2.0687, 2.0639, 2.0595, 2.0555, 2.0518, 2.0484, 2.0452, 2.0423};
  if (df <= 30) return kTable[static_cast<size_t>(df - 1)];
  const double z = kZ975, n = df;
  const double z3 = z * z * z, z5 = z3 * z * z, z7 = z5 * z * z;
  return z + (z3 + z) / (4 * n) + (5 * z5 + 16 * z3 + 3 * z) / (96 * n * n) +
         (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * n * n * n);
}

Interval MeanInterval95(const std::vector<double>& x) {
  LOCO_DEMAND(x.size() >= 2, "MeanInterval95 needs two values");
  const double m = Mean(x);
  const double half = StudentT975(static_cast<int>(x.size()) - 1) * SampleStd(x) / std::sqrt(static_cast<double>(x.size()));
  return {m - half, m + half};
}

Interval WilsonInterval(int successes, int n, double z) {
  LOCO_DEMAND(n >= 1 && successes >= 0 && successes <= n, "WilsonInterval: need 0 <= successes <= n, n >= 1");
  const double nd = n, p = successes / nd, z2 = z * z;
  const double denom = 1.0 + z2 / nd;
  const double centre = (p + z2 / (2 * nd)) / denom;
  const double half = z * std::sqrt(p * (1 - p) / nd + z2 / (4 * nd * nd)) / denom;
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

double McNemarExactPValue(int b, int c) {
  LOCO_DEMAND(b >= 0 && c >= 0, "McNemarExactPValue: negative count");
  const int n = b + c;
  if (n == 0) return 1.0;
  // P(X = k) = C(n, k) / 2^n in logarithms: 2^n underflows a double beyond n = 1074.
  const auto log_pmf = [n](int k) {
    return std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0) - n * std::log(2.0);
  };
  double tail = 0.0;
  for (int k = 0; k <= std::min(b, c); ++k) tail += std::exp(log_pmf(k));
  return std::min(1.0, 2.0 * tail);
}

}  // namespace locobench::metrics
