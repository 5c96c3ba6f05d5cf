// What `compare` and `report` do with a results.json they accept (reports/): aggregates and thresholds, the paired
// comparison of the file with itself and the gate's rules, and summary.md and the comparison's Markdown, on arbitrary
// bytes. fuzz_journal stops at the reader; this one goes on through everything downstream of it. Seeds:
// tests/reports/data.
#include "common/error.h"
#include "metrics/metric_registry.h"
#include "reports/aggregation.h"
#include "reports/compare.h"
#include "reports/compare_markdown.h"
#include "reports/gate_rules.h"
#include "reports/results_json.h"
#include "reports/summary_md.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace reports = locobench::reports;
  static const locobench::metrics::MetricRegistry registry = locobench::metrics::MakeDefaultMetricRegistry();
  static const std::vector<reports::GateRule> rules = reports::DefaultGateRules(registry);
  try {
    reports::Results results =
        reports::ResultsFromJsonString(std::string(reinterpret_cast<const char*>(data), size), "results.json");
    reports::FillAggregatesAndThresholds(&results);
    (void)reports::SummaryMarkdown(results);
    const reports::CompareSide side{"results.json", &results.episodes, ""};
    const reports::Comparison comparison =
        reports::CompareEpisodes(side, side, {"fell", "lin_vel_error_mps", "yaw_rate_error_radps", "progress_ratio"});
    const std::vector<reports::GateCheck> checks = reports::EvaluateGate(comparison, rules);
    (void)reports::ComparisonMarkdown(comparison, checks);
    (void)reports::GatePassed(checks);
  } catch (const locobench::InputError&) {
  }
  return 0;
}
