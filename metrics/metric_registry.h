// MetricRegistry: the explicit name → function table of episode metrics (style.md convention 7). results.json lists
// metrics by these names; each entry's formula is in the header of the function it calls and in docs/metrics.md.
//
// Names are snake_case with a unit suffix. Per-foot variants append ".FL", ".FR", ".RL", ".RR"; per command segment
// variants of the tracking errors append ".seg<k>" (only for episodes whose schedule has two or more segments, since
// with one segment ".seg0" would repeat the episode value).
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "metrics/episode_record.h"
#include "metrics/metric_value.h"

namespace locobench::metrics {

// Which direction is an improvement: used by comparisons to colour a delta, never by the metric itself.
enum class Better { kLower, kHigher, kNeither };

struct MetricInfo {
  std::string name;         // results.json key
  std::string unit;         // "m/s", "rad", "-" for ratios
  std::string description;  // one line; the formula lives in the header and docs/metrics.md
  Better better = Better::kNeither;
  MetricRange range;  // metric_value.h
  std::function<MetricValue(const EpisodeRecord&)> compute;
};

class MetricRegistry {
 public:
  // Throws InternalError on a duplicate name (a table bug, not user input).
  void Add(MetricInfo info);

  const std::vector<MetricInfo>& metrics() const { return metrics_; }
  // nullptr when unknown. A ".seg<k>" name resolves to its base metric's entry.
  const MetricInfo* Find(std::string_view name) const;

  // Every metric of the table, plus the per-segment tracking keys.
  MetricMap ComputeAll(const EpisodeRecord& record) const;

 private:
  std::vector<MetricInfo> metrics_;
};

// The built-in table, in the order of docs/metrics.md. Built on each call: no mutable global state.
MetricRegistry MakeDefaultMetricRegistry();

// Shorthand for MakeDefaultMetricRegistry().ComputeAll(record).
MetricMap ComputeEpisodeMetrics(const EpisodeRecord& record);

}  // namespace locobench::metrics
