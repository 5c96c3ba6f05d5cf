// Aggregates of episode metrics over the episodes of one cell (robot × policy × terrain × difficulty × command,
// grouped by reports/): per metric n, mean, std, median and a 95 % t-interval for the mean (statistics.h); and the
// success rate with its 95 % Wilson interval.
//
// The interval of a metric whose values are bounded by definition (MetricRange in metric_value.h, one per registry
// entry: errors ≥ 0, fractions in [0, 1]) is clamped to those bounds: the t-interval is symmetric and with few, skewed
// values (3 seeds, one of them far off) reaches below 0, where the mean cannot be. Clamping only removes values the
// mean cannot take, so the coverage does not drop.
//
// Missing values (MetricValue without value) are not averaged: they are counted in n_missing, so a table can show
// "time_to_fall_s: mean of 2 falls, 8 without". Fields needing more values than there are stay missing: std and the
// interval need n ≥ 2, mean and median n ≥ 1.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "metrics/metric_value.h"

namespace locobench::metrics {

struct MetricSummary {
  int n = 0;          // episodes with a value
  int n_missing = 0;  // episodes without one
  std::optional<double> mean, std, median;
  std::optional<double> ci_low, ci_high;  // 95 % t-interval for the mean
};

MetricSummary SummarizeMetric(const std::vector<MetricValue>& values, const MetricRange& range = kUnbounded);

struct SuccessRate {
  int successes = 0;
  int n = 0;                             // episodes counted (status other than "error")
  std::optional<double> rate;            // successes / n; missing when n == 0
  std::optional<double> lower, upper;    // 95 % Wilson interval
};

// successes of n; n == 0 gives missing rate and bounds.
SuccessRate MakeSuccessRate(int successes, int n);

// Summaries of every metric name that appears in any of the maps (a name absent from a map counts as missing), each
// clamped to its range in the default registry (names it does not know are unbounded).
std::map<std::string, MetricSummary> SummarizeMetricMaps(const std::vector<const MetricMap*>& episodes);

}  // namespace locobench::metrics
