// The regression gate of `locobench compare` (docs/compare.md): rules with magnitudes, checked per cell or curve of a
// Comparison (compare.h). A check fails only when the change is both larger than the rule's magnitude and
// statistically significant at 5 %, so that seed noise does not fail a nightly and a tiny, certain change does not
// either.
//
//   success_drop=X          per cell: rate_A − rate_B > X and the exact McNemar p < 0.05
//   threshold_drop=X        per curve: point_A − point_B > X (difficulty units) and B's threshold interval lies
//                           wholly below A's (ThresholdComparison::significant)
//   threshold_drop:PARAM=X  the same with the drop in a swept terrain parameter's units (step_height_m: metres);
//                           curves that do not sweep PARAM are n/a
//   metric_worse:NAME=X     per cell: the paired mean difference moved against NAME's direction (metrics::Better)
//                           by more than X (NAME's unit) and its 95 % interval excludes 0
//
// Besides the rules, every cell with a paired `error` episode on either side fails ("no_errors"): a harness failure
// makes the comparison incomplete and must not pass as a pass.
// A check that lacks the data to decide (no scored pair, fewer than two values, no curve) is "n/a": not a failure.
//
// Power: each check says the smallest change it could detect with its data at its level (GateCheck::detectable, in
// the rule's unit): success_drop: d/n, where d is the fewest discordant pairs, all one way, that make McNemar's
// exact p < 0.05 (d = 6) and n the scored pairs; metric_worse: the half-width of the 95 % paired interval (a mean
// difference wider than it excludes 0); threshold_drop: how far apart the two points must be for B's interval to
// lie wholly below A's, with the intervals' shapes as measured: (A − lower_A) + (upper_B − B). A check that did not
// fail and could not detect a change of its own magnitude (detectable > magnitude) is "underpowered": it cannot
// tell. It fails the gate unless underpowered checks are allowed (compare --allow-underpowered).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "metrics/metric_registry.h"
#include "reports/compare.h"

namespace locobench::reports {

enum class RuleKind { kSuccessDrop, kThresholdDrop, kMetricWorse, kNoErrors };
std::string_view ToString(RuleKind kind);  // "success_drop", "threshold_drop", "metric_worse", "no_errors"

struct GateRule {
  RuleKind kind = RuleKind::kSuccessDrop;
  std::string metric;      // metric_worse: the metric; threshold_drop: the swept terrain parameter, or "" (difficulty)
  double magnitude = 0.0;  // ≥ 0, finite
  std::string text;        // as written, e.g. "metric_worse:lin_vel_error_mps=0.05"
};

// Parses and checks one rule: an unknown kind, a malformed rule, an unknown metric, a metric without a direction, or a
// magnitude that is not a finite number ≥ 0 throws InputError("", "--fail-on", what is wrong, naming the rule).
GateRule ParseGateRule(std::string_view text, const metrics::MetricRegistry& registry);

// Every registry name, comma-separated, for "unknown metric" messages.
std::string KnownMetricNames(const metrics::MetricRegistry& registry);

// Used when no --fail-on is given: success_drop=0.1, threshold_drop=0.1, metric_worse:lin_vel_error_mps=0.05,
// metric_worse:yaw_rate_error_radps=0.1.
std::vector<GateRule> DefaultGateRules(const metrics::MetricRegistry& registry);

enum class CheckResult { kPass, kFail, kNotApplicable, kUnderpowered };
std::string_view ToString(CheckResult result);  // "pass", "fail", "n/a", "underpowered"

struct GateCheck {
  std::string rule;  // GateRule::text, or "no_errors"
  RuleKind kind = RuleKind::kNoErrors;
  std::string subject;  // the cell ("go1/builtin:trot/flat@0/forward_0.5") or curve ("go1/builtin:trot/stairs/fwd")
  CheckResult result = CheckResult::kPass;
  std::string message;  // what was measured, e.g. "success 1 → 0.4 (drop 0.6 > 0.1), McNemar p = 0.031"
  // The smallest change this check could detect (rule's unit; +inf: none at all); empty for no_errors and n/a.
  std::optional<double> detectable;
};

// One check per cell × rule (curve × rule for threshold_drop), plus no_errors per cell; rules in the given order.
std::vector<GateCheck> EvaluateGate(const Comparison& comparison, const std::vector<GateRule>& rules);

// No check failed, and none was underpowered unless allow_underpowered (n/a checks do not fail).
bool GatePassed(const std::vector<GateCheck>& checks, bool allow_underpowered = false);

// The fewest discordant pairs, all one way, with McNemar's exact p below the gate's level (6 at 0.05).
int MinimumDiscordantPairs();

// "0.0833 [0.0727, 0.094]", or beyond the range "below_range 0.00 [-inf, 0.00]" (the bounds compared).
std::string ThresholdBoundsText(const ThresholdBounds& b);

// "go1/builtin:trot/flat@0/forward_0.5"
std::string CellLabel(const AggregateKey& key);

}  // namespace locobench::reports
