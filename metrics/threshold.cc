#include "metrics/threshold.h"

#include <algorithm>
#include <limits>

#include "common/error.h"
#include "metrics/statistics.h"

namespace locobench::metrics {

std::string ToString(ThresholdStatus status) {
  switch (status) {
    case ThresholdStatus::kCrossed: return "crossed";
    case ThresholdStatus::kBelowRange: return "below_range";
    case ThresholdStatus::kAboveRange: return "above_range";
    case ThresholdStatus::kNoData: return "no_data";
  }
  return "no_data";
}

std::optional<double> FirstFallThrough(const std::vector<double>& difficulty, const std::vector<double>& rate,
                                       double level) {
  LOCO_DEMAND(difficulty.size() == rate.size(), "FirstFallThrough: size mismatch");
  if (rate.empty() || rate.front() < level) return std::nullopt;
  for (size_t k = 1; k < rate.size(); ++k) {
    if (rate[k] < level && rate[k - 1] >= level) {
      const double t = (rate[k - 1] - level) / (rate[k - 1] - rate[k]);
      return difficulty[k - 1] + t * (difficulty[k] - difficulty[k - 1]);
    }
  }
  return std::nullopt;
}

Threshold SuccessThreshold(std::vector<SuccessPoint> points, double level) {
  points.erase(std::remove_if(points.begin(), points.end(), [](const SuccessPoint& p) { return p.n <= 0; }),
               points.end());
  std::stable_sort(points.begin(), points.end(),
                   [](const SuccessPoint& a, const SuccessPoint& b) { return a.difficulty < b.difficulty; });
  Threshold t;
  t.level = level;
  if (points.empty()) return t;
  std::vector<double> d, r, lo, hi;
  for (const SuccessPoint& p : points) {
    const Interval w = WilsonInterval(p.successes, p.n);
    d.push_back(p.difficulty);
    r.push_back(static_cast<double>(p.successes) / p.n);
    lo.push_back(w.lower);
    hi.push_back(w.upper);
  }
  t.difficulty = FirstFallThrough(d, r, level);
  t.lower = FirstFallThrough(d, lo, level);
  t.upper = FirstFallThrough(d, hi, level);
  if (t.difficulty) {
    t.status = ThresholdStatus::kCrossed;
  } else {
    t.status = r.front() < level ? ThresholdStatus::kBelowRange : ThresholdStatus::kAboveRange;
  }
  return t;
}

AxisBounds BoundOnAxis(const Threshold& threshold, double x_min, double x_max, const SuccessPoint& easiest) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const Interval first = WilsonInterval(easiest.successes, easiest.n);
  AxisBounds b;
  if (threshold.difficulty) {
    b.point = *threshold.difficulty;
  } else {
    b.point = threshold.status == ThresholdStatus::kBelowRange ? x_min : x_max;
  }
  b.lower = threshold.lower ? *threshold.lower : (first.lower < threshold.level ? -kInf : x_max);
  b.upper = threshold.upper ? *threshold.upper : (first.upper < threshold.level ? x_min : kInf);
  return b;
}

}  // namespace locobench::metrics
