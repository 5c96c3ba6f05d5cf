#include "bench/compare_command.h"

#include <algorithm>
#include <iostream>
#include <set>

#include "bench/command.h"
#include "bench/report_command.h"
#include "common/error.h"
#include "common/output_file.h"
#include "reports/compare.h"
#include "reports/compare_json.h"
#include "reports/compare_markdown.h"
#include "reports/gate_rules.h"
#include "reports/junit.h"
#include "reports/results_json.h"

namespace locobench::bench {
namespace {

struct CompareArgs {
  std::string a, b;
  std::vector<std::string> policies;
  std::vector<std::string> metrics;
  std::vector<std::string> rules;
  std::string json;   // FILE or "-"
  std::string junit;  // FILE
  bool allow_underpowered = false;
};

// The headline metrics compared when --metric is not given (success is always compared).
const std::vector<std::string> kDefaultMetrics{"fell", "lin_vel_error_mps", "yaw_rate_error_radps", "progress_ratio"};

std::vector<reports::GateRule> ParseRules(const std::vector<std::string>& texts,
                                          const metrics::MetricRegistry& registry) {
  if (texts.empty()) return reports::DefaultGateRules(registry);
  if (texts.size() == 1 && texts[0] == "none") return {};
  std::vector<reports::GateRule> rules;
  for (const std::string& text : texts) {
    if (text == "none") throw InputError("", "--fail-on", "'none' cannot be combined with rules");
    rules.push_back(reports::ParseGateRule(text, registry));
  }
  return rules;
}

// --metric's names (or the defaults), then the metrics rules name; "success" is compared apart.
std::vector<std::string> MetricsToCompare(const CompareArgs& args, const std::vector<reports::GateRule>& rules,
                                          const metrics::MetricRegistry& registry) {
  std::vector<std::string> names;
  const auto add = [&names](const std::string& name) {
    if (name != "success" && std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  };
  for (const std::string& name : args.metrics) {
    if (registry.Find(name) == nullptr) {
      throw InputError("", "--metric", "unknown metric '" + name + "'; known: " + reports::KnownMetricNames(registry));
    }
    add(name);
  }
  if (args.metrics.empty()) {
    for (const std::string& name : kDefaultMetrics) add(name);
  }
  for (const reports::GateRule& rule : rules) {
    if (rule.kind == reports::RuleKind::kMetricWorse) add(rule.metric);
  }
  return names;
}

void CheckPolicy(const reports::Results& results, const std::string& path, const std::string& policy) {
  std::set<std::string> policies;
  for (const reports::EpisodeRow& e : results.episodes) policies.insert(e.policy);
  if (policies.count(policy)) return;
  std::string names;
  for (const std::string& p : policies) names += (names.empty() ? "" : ", ") + p;
  throw InputError(path, "--policy", "no episodes of policy '" + policy + "'; policies there: " + names);
}

// A threshold_drop:PARAM rule whose PARAM no compared curve sweeps is a misspelling, not a pass.
void CheckSweptParameters(const std::vector<reports::GateRule>& rules, const reports::Comparison& comparison) {
  std::set<std::string> swept;
  for (const reports::ThresholdComparison& t : comparison.thresholds) {
    for (const auto& [name, per_difficulty] : t.per_difficulty) swept.insert(name);
  }
  for (const reports::GateRule& rule : rules) {
    if (rule.kind != reports::RuleKind::kThresholdDrop || rule.metric.empty() || swept.count(rule.metric)) continue;
    std::string names;
    for (const std::string& n : swept) names += (names.empty() ? "" : ", ") + n;
    throw InputError("", "--fail-on",
                     "'" + rule.text + "': no compared threshold curve sweeps " + rule.metric +
                         (names.empty() ? " (no curve sweeps a parameter)" : "; swept: " + names));
  }
}

void RunCompare(const CompareArgs& args) {
  const metrics::MetricRegistry registry = metrics::MakeDefaultMetricRegistry();
  const std::vector<reports::GateRule> rules = ParseRules(args.rules, registry);
  const std::vector<std::string> metric_names = MetricsToCompare(args, rules, registry);
  if (!args.policies.empty() && args.policies.size() != 2) {
    throw InputError("", "--policy", "give it twice (baseline, candidate) or not at all");
  }
  const bool across_policies = !args.policies.empty();
  if (args.b.empty() && !across_policies) {
    throw InputError("", "B", "a candidate to compare with: a second results directory, or --policy P --policy Q");
  }
  // Before anything is read or printed: a target that cannot be written stops the command with nothing written.
  if (!args.json.empty() && args.json != "-") RefuseNonRegularTarget(args.json);
  if (!args.junit.empty()) RefuseNonRegularTarget(args.junit);
  const std::string path_a = ResultsJsonPath(args.a);
  const std::string path_b = args.b.empty() ? path_a : ResultsJsonPath(args.b);
  const reports::Results a = reports::ReadResultsJson(path_a);
  const reports::Results b = args.b.empty() ? a : reports::ReadResultsJson(path_b);
  reports::CompareSide side_a{path_a, &a.episodes, ""}, side_b{path_b, &b.episodes, ""};
  if (across_policies) {
    CheckPolicy(a, path_a, args.policies[0]);
    CheckPolicy(b, path_b, args.policies[1]);
    side_a.policy = args.policies[0];
    side_b.policy = args.policies[1];
    side_a.label += " (policy " + side_a.policy + ")";
    side_b.label += " (policy " + side_b.policy + ")";
  }
  const reports::Comparison comparison = reports::CompareEpisodes(side_a, side_b, metric_names);
  if (comparison.pairs() == 0) {
    throw InputError(side_b.label, "episodes",
                     "no episode pairs in common with " + side_a.label + " (A has " +
                         std::to_string(comparison.unpaired_a.size()) + " episodes, B " +
                         std::to_string(comparison.unpaired_b.size()) +
                         (across_policies ? "; pairs need the same robot, terrain, difficulty, command and seed)"
                                          : "; pairs need the same episode id)"));
  }
  CheckSweptParameters(rules, comparison);
  const std::vector<reports::GateCheck> checks = reports::EvaluateGate(comparison, rules);

  if (args.json == "-") {
    std::cout << reports::ComparisonToJsonString(comparison, rules, checks, args.allow_underpowered);
  } else {
    std::cout << reports::ComparisonMarkdown(comparison, checks, args.allow_underpowered);
    if (!args.json.empty()) {
      WriteFileAtomically(args.json,
                          reports::ComparisonToJsonString(comparison, rules, checks, args.allow_underpowered));
    }
  }
  if (!args.junit.empty()) WriteFileAtomically(args.junit, reports::JunitXml(checks, args.allow_underpowered));
  if (!reports::GatePassed(checks, args.allow_underpowered)) throw CLI::RuntimeError(1);
}

}  // namespace

void AddCompareCommand(CLI::App& root) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* compare = root.add_subcommand(
      "compare",
      "compare two results (A = baseline, B = candidate) or two policies of one results directory, episode by "
      "episode (paired by seed), and gate on it: exit 0 pass, 1 regression or cannot tell, 2 bad input "
      "(docs/compare.md)");
  compare->add_option("A", args->a, "baseline results directory or results.json")->required();
  compare->add_option("B", args->b, "candidate results directory or results.json (default with --policy: A)");
  compare->add_option("--policy", args->policies,
                      "twice: --policy P --policy Q compares policy P (in A) with policy Q (in B, or A), pairing "
                      "episodes with the same robot, terrain, difficulty, command and seed");
  compare->add_option("--metric", args->metrics,
                      "metric to compare (repeatable; default: fell, lin_vel_error_mps, yaw_rate_error_radps, "
                      "progress_ratio; success is always compared)");
  compare->add_option(
      "--fail-on", args->rules,
      "gate rule (repeatable): success_drop=X (success rate drops by more than X, McNemar p < 0.05), "
      "threshold_drop=X (50 % threshold falls by more than X difficulty and the intervals separate; "
      "threshold_drop:PARAM=X: by X in a swept terrain parameter, e.g. step_height_m), "
      "metric_worse:METRIC=X (paired mean worse by more than X in METRIC's unit, 95 % interval excludes 0); "
      "'none': no rules. Default: success_drop=0.1 threshold_drop=0.1 metric_worse:lin_vel_error_mps=0.05 "
      "metric_worse:yaw_rate_error_radps=0.1. Cells with error episodes always fail");
  compare->add_option("--json", args->json, "write the comparison as JSON to FILE ('-': stdout instead of Markdown)")
      ->check(NonEmptyPath());
  compare->add_option("--junit", args->junit, "write the checks as a JUnit XML report to FILE, for CI")
      ->check(NonEmptyPath());
  compare->add_flag("--allow-underpowered", args->allow_underpowered,
                    "pass checks that could not detect their rule's magnitude (too few pairs, too wide intervals) "
                    "instead of failing them as 'cannot tell'");
  compare->callback([args] { RunCompare(*args); });
}

}  // namespace locobench::bench
