#include "reports/compare.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "metrics/metric_registry.h"
#include "reports/summary_md.h"

namespace locobench::reports {
namespace {

struct Estimate {
  std::optional<double> mean, low, high;
};

MetricDelta Delta(const AggregateKey& key, const std::string& name, const Estimate& a, const Estimate& b,
                  metrics::Better better) {
  MetricDelta d;
  d.key = key;
  d.metric = name;
  d.mean_a = a.mean;
  d.mean_b = b.mean;
  if (a.mean && b.mean) {
    d.delta = *b.mean - *a.mean;
    if (*a.mean != 0.0) d.relative = *d.delta / std::abs(*a.mean);
  }
  if (!(a.low && a.high && b.low && b.high && d.delta)) {
    d.verdict = "n/a";
  } else if (*b.low > *a.high || *b.high < *a.low) {
    const bool up = *d.delta > 0.0;
    if (better == metrics::Better::kNeither) d.verdict = "changed";
    else d.verdict = (up == (better == metrics::Better::kHigher)) ? "better" : "worse";
  } else {
    d.verdict = "same";
  }
  return d;
}

}  // namespace

Comparison CompareResults(const Results& a, const Results& b, const std::vector<std::string>& metric_names) {
  const metrics::MetricRegistry registry = metrics::MakeDefaultMetricRegistry();
  std::map<AggregateKey, const AggregateRow*> cells_a, cells_b;
  for (const AggregateRow& r : a.aggregates) cells_a[r.key] = &r;
  for (const AggregateRow& r : b.aggregates) cells_b[r.key] = &r;
  Comparison out;
  for (const auto& [key, ra] : cells_a) {
    const auto it = cells_b.find(key);
    if (it == cells_b.end()) {
      out.only_in_a.push_back(key);
      continue;
    }
    const AggregateRow* rb = it->second;
    const auto wanted = [&](const std::string& name) {
      return metric_names.empty() || std::find(metric_names.begin(), metric_names.end(), name) != metric_names.end();
    };
    if (wanted("success_rate")) {
      out.rows.push_back(Delta(key, "success_rate", {ra->success_rate.rate, ra->success_rate.lower, ra->success_rate.upper},
                               {rb->success_rate.rate, rb->success_rate.lower, rb->success_rate.upper},
                               metrics::Better::kHigher));
    }
    for (const auto& [name, sa] : ra->metrics) {
      const auto sb = rb->metrics.find(name);
      if (sb == rb->metrics.end() || !wanted(name)) continue;
      const metrics::MetricInfo* info = registry.Find(name);
      out.rows.push_back(Delta(key, name, {sa.mean, sa.ci_low, sa.ci_high},
                               {sb->second.mean, sb->second.ci_low, sb->second.ci_high},
                               info ? info->better : metrics::Better::kNeither));
    }
  }
  for (const auto& [key, rb] : cells_b) {
    if (!cells_a.count(key)) out.only_in_b.push_back(key);
  }
  return out;
}

std::string ComparisonMarkdown(const Comparison& c) {
  const auto opt = [](const std::optional<double>& v) { return v ? FormatSignificant(*v) : std::string("–"); };
  const auto cell = [](const AggregateKey& k) {
    return k.robot + " | " + k.policy + " | " + k.terrain_type + " | " + FormatSignificant(k.difficulty, 2) + " | " +
           k.command;
  };
  std::string md = "| robot | policy | terrain | difficulty | command | metric | A | B | B − A | relative | verdict |\n"
                   "|---|---|---|---:|---|---|---:|---:|---:|---:|---|\n";
  for (const MetricDelta& d : c.rows) {
    std::string rel = "–";
    if (d.relative) rel = FormatSignificant(100.0 * *d.relative) + " %";
    md += "| " + cell(d.key) + " | " + d.metric + " | " + opt(d.mean_a) + " | " + opt(d.mean_b) + " | " +
          opt(d.delta) + " | " + rel + " | " + d.verdict + " |\n";
  }
  for (const AggregateKey& k : c.only_in_a) md += "\nonly in A: " + cell(k);
  for (const AggregateKey& k : c.only_in_b) md += "\nonly in B: " + cell(k);
  if (!c.only_in_a.empty() || !c.only_in_b.empty()) md += "\n";
  return md;
}

}  // namespace locobench::reports
