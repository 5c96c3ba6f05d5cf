// MetricValue: one metric of one episode. A metric that cannot be computed (no complete swing, a robot that never
// moved, no fall to time) has no value and says why: results.json writes it as null plus that status, never as NaN.
#pragma once

#include <cmath>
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

// Metrics of one episode by name (results.json "metrics"); std::map so every listing is in one deterministic order.
using MetricMap = std::map<std::string, MetricValue>;

}  // namespace locobench::metrics
