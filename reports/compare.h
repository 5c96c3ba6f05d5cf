// Comparing two results (`locobench compare A B`): per aggregate cell present in both, per metric, the change of
// the mean from A to B and whether it is outside the noise.
//
//   delta = mean_B − mean_A, relative = delta / |mean_A| (missing when mean_A = 0).
//   verdict: "better" / "worse" when the two 95 % intervals (t-intervals of the means; Wilson for success_rate) do not
//   overlap and the metric has a direction (metrics::Better); "changed" for non-overlapping intervals of a metric
//   without one; "same" when they overlap; "n/a" when either side lacks an interval.
// Non-overlap of two 95 % intervals is a conservative test (stricter than a 5 % two-sample test): a "same" is not
// proof of no change, a "better" is a change worth reading.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "reports/results_model.h"

namespace locobench::reports {

struct MetricDelta {
  AggregateKey key;
  std::string metric;  // a metric name, or "success_rate"
  std::optional<double> mean_a, mean_b, delta, relative;
  std::string verdict;  // "better", "worse", "changed", "same", "n/a"
};

struct Comparison {
  std::vector<MetricDelta> rows;        // cells in key order, metrics in name order (success_rate first)
  std::vector<AggregateKey> only_in_a;  // cells one side lacks
  std::vector<AggregateKey> only_in_b;
};

// `metric_names` empty: every metric both sides have for a cell.
Comparison CompareResults(const Results& a, const Results& b, const std::vector<std::string>& metric_names = {});

// Markdown table of the rows, then the unmatched cells.
std::string ComparisonMarkdown(const Comparison& comparison);

}  // namespace locobench::reports
