// Difficulty threshold: where the success rate of one robot × policy × terrain type falls through a level (50 %)
// as terrain difficulty increases (the sweep curve's crossing).
//
// Points are sorted by difficulty. The estimate is the first crossing of the success-rate curve r(d): the first k
// with r_k < level and r_{k−1} ≥ level, interpolated linearly between the two points:
//   d* = d_{k−1} + (r_{k−1} − level) / (r_{k−1} − r_k) · (d_k − d_{k−1}).
// Its interval takes the same first crossing of the Wilson bound curves (statistics.h): the lower Wilson bound falls
// through the level first and gives the interval's lower end, the upper Wilson bound gives its upper end. This is a
// pointwise construction (not a simultaneous band), adequate for reading a sweep, documented as such.
// A curve already below the level at the first difficulty has no crossing in range ("below_range"), one that never
// falls below it neither ("above_range"); such ends are missing, meaning "beyond the tested difficulties".
// A non-monotone curve (success recovering at a harder level) reports its first crossing.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace locobench::metrics {

struct SuccessPoint {
  double difficulty = 0.0;
  int successes = 0;
  int n = 0;  // points with n == 0 are ignored
};

enum class ThresholdStatus { kCrossed, kBelowRange, kAboveRange, kNoData };
std::string ToString(ThresholdStatus status);  // "crossed", "below_range", "above_range", "no_data"

struct Threshold {
  ThresholdStatus status = ThresholdStatus::kNoData;
  double level = 0.5;
  std::optional<double> difficulty;  // d*
  std::optional<double> lower;       // from the Wilson lower bounds
  std::optional<double> upper;       // from the Wilson upper bounds
};

Threshold SuccessThreshold(std::vector<SuccessPoint> points, double level = 0.5);

// A threshold's point and interval as numbers on its axis, with the ends beyond the tested range [x_min, x_max] made
// conservative: a lower end that never crossed counts as x_max, one already below at the easiest point as −∞; an
// upper end below at the easiest counts as x_min, one that never crossed as +∞. The point: d* when crossed, else the
// tested end it lies beyond. `easiest` is the success count at x_min (whose Wilson interval says which case holds).
struct AxisBounds {
  double point = 0.0, lower = 0.0, upper = 0.0;
};
AxisBounds BoundOnAxis(const Threshold& threshold, double x_min, double x_max, const SuccessPoint& easiest);

// First crossing of a curve (d_k, r_k) through level as above; missing if none. Exposed for tests.
std::optional<double> FirstFallThrough(const std::vector<double>& difficulty, const std::vector<double>& rate,
                                       double level);

}  // namespace locobench::metrics
