// MetricValue: one metric of one episode. A metric that cannot be computed (no complete swing, a robot that never
// moved, no fall to time) has no value and says why: results.json writes it as null plus that status, never as NaN.
#pragma once

#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <string>

namespace locobench::metrics {

struct MetricValue {
  std::optional<double> value;  // finite whenever present
  std::string status;           // empty when value is present; otherwise why there is none ("no fall")

  static MetricValue Of(double v) {
    // A non-finite result is never passed on as a number: it becomes an explicit missing value.
    if (!std::isfinite(v)) return Missing("non-finite result");
    return MetricValue{v, ""};
  }
  static MetricValue Missing(std::string why) { return MetricValue{std::nullopt, std::move(why)}; }
  bool has_value() const { return value.has_value(); }
};

// The values a metric can take by its definition (a norm is ≥ 0, a fraction in [0, 1]); each registry entry has one
// (metric_registry.h). An interval for the mean is clamped to it (aggregate.h), since the mean cannot lie outside.
struct MetricRange {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
};
inline constexpr MetricRange kUnbounded{};
inline constexpr MetricRange kNonNegative{0.0, std::numeric_limits<double>::infinity()};
inline constexpr MetricRange kFraction{0.0, 1.0};

// Metrics of one episode by name (results.json "metrics"); std::map so every listing is in one deterministic order.
using MetricMap = std::map<std::string, MetricValue>;

}  // namespace locobench::metrics
