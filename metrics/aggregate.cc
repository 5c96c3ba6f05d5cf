#include "metrics/aggregate.h"

#include <algorithm>
#include <set>

#include "metrics/metric_registry.h"
#include "metrics/statistics.h"

namespace locobench::metrics {

MetricSummary SummarizeMetric(const std::vector<MetricValue>& values, const MetricRange& range) {
  std::vector<double> x;
  MetricSummary s;
  for (const MetricValue& v : values) {
    if (v.has_value()) {
      x.push_back(*v.value);
    } else {
      ++s.n_missing;
    }
  }
  s.n = static_cast<int>(x.size());
  if (s.n >= 1) {
    s.mean = Mean(x);
    s.median = Median(x);
  }
  if (s.n >= 2) {
    s.std = SampleStd(x);
    const Interval ci = MeanInterval95(x);
    s.ci_low = std::clamp(ci.lower, range.lower, range.upper);
    s.ci_high = std::clamp(ci.upper, range.lower, range.upper);
  }
  return s;
}

SuccessRate MakeSuccessRate(int successes, int n) {
  SuccessRate r;
  r.successes = successes;
  r.n = n;
  if (n > 0) {
    r.rate = static_cast<double>(successes) / n;
    const Interval ci = WilsonInterval(successes, n);
    r.lower = ci.lower;
    r.upper = ci.upper;
  }
  return r;
}

std::map<std::string, MetricSummary> SummarizeMetricMaps(const std::vector<const MetricMap*>& episodes) {
  std::set<std::string> names;
  for (const MetricMap* m : episodes) {
    for (const auto& [name, value] : *m) names.insert(name);
  }
  const MetricRegistry registry = MakeDefaultMetricRegistry();
  std::map<std::string, MetricSummary> out;
  for (const std::string& name : names) {
    std::vector<MetricValue> values;
    for (const MetricMap* m : episodes) {
      const auto it = m->find(name);
      values.push_back(it != m->end() ? it->second : MetricValue::Missing("not computed"));
    }
    const MetricInfo* info = registry.Find(name);
    out[name] = SummarizeMetric(values, info ? info->range : kUnbounded);
  }
  return out;
}

}  // namespace locobench::metrics
