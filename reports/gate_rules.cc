#include "reports/gate_rules.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "common/error.h"
#include "common/json_fields.h"
#include "metrics/statistics.h"
#include "reports/summary_md.h"

namespace locobench::reports {
namespace {

constexpr double kAlpha = 0.05;  // McNemar's level; the metric and threshold tests use 95 % intervals to match

[[noreturn]] void BadRule(std::string_view text, const std::string& what) {
  throw InputError("", "--fail-on", "'" + std::string(text) + "': " + what);
}

double ParseMagnitude(std::string_view text, std::string_view value) {
  double v = 0.0;
  const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), v);
  if (value.empty() || error != std::errc() || end != value.data() + value.size()) {
    // A unit after the number ("0.01 m"): the unit is in the rule's name (threshold_drop:step_height_m=0.01).
    if (error == std::errc() && end != value.data()) {
      BadRule(text,
              "the magnitude must be a plain number in the rule's unit (threshold_drop: difficulty, "
              "threshold_drop:PARAM: PARAM's, metric_worse:METRIC: METRIC's), got '" +
                  std::string(value) + "'");
    }
    BadRule(text, "the magnitude must be a number, got '" + std::string(value) + "'");
  }
  if (!std::isfinite(v) || v < 0.0)
    BadRule(text, "the magnitude must be a finite number >= 0, got " + std::string(value));
  return v;
}

// Sets the check's power and, when it passed but could not have detected its own magnitude, makes it underpowered.
void ApplyPower(GateCheck* check, double detectable, double magnitude) {
  check->detectable = detectable;
  check->message += "; detects >= " + (std::isfinite(detectable) ? FormatSignificant(detectable) : std::string("none"));
  if (check->result == CheckResult::kPass && !(detectable <= magnitude)) {
    check->result = CheckResult::kUnderpowered;
    check->message += ", more than the rule's " + FormatSignificant(magnitude) + ": underpowered";
  }
}

std::string Signed(double v) {
  std::string text = FormatSignificant(v);
  if (v >= 0.0) text.insert(text.begin(), '+');
  return text;
}

GateCheck SuccessCheck(const GateRule& rule, const CellComparison& c) {
  GateCheck check{rule.text, rule.kind, CellLabel(c.key), CheckResult::kPass, "", std::nullopt};
  const SuccessComparison& s = c.success;
  if (!s.drop) {
    check.result = CheckResult::kNotApplicable;
    check.message = "no scored pair";
    return check;
  }
  // "A drop of X or more": rates are counts over n, so a drop can equal X exactly, and the power below (d/n) is the
  // smallest drop that fails. The tolerance absorbs the rounding of rate differences (1 − 0.8 < 0.2 in doubles).
  const bool large = *s.drop >= rule.magnitude - 1e-9, significant = s.p_value < kAlpha;
  check.result = large && significant ? CheckResult::kFail : CheckResult::kPass;
  check.message = "success " + FormatSignificant(*s.rate_a) + " -> " + FormatSignificant(*s.rate_b) + " over " +
                  std::to_string(s.n) + " pairs (drop " + FormatSignificant(*s.drop) + (large ? " >= " : " < ") +
                  FormatSignificant(rule.magnitude) + "), McNemar p = " + FormatSignificant(s.p_value) + " on " +
                  std::to_string(s.a_only) + "/" + std::to_string(s.b_only) + " discordant pairs" +
                  (significant ? "" : " (not significant)");
  ApplyPower(&check, s.n >= MinimumDiscordantPairs() ? static_cast<double>(MinimumDiscordantPairs()) / s.n : INFINITY,
             rule.magnitude);
  return check;
}

GateCheck MetricCheck(const GateRule& rule, const CellComparison& c) {
  GateCheck check{rule.text, rule.kind, CellLabel(c.key), CheckResult::kPass, "", std::nullopt};
  const MetricComparison* m = nullptr;
  for (const MetricComparison& candidate : c.metrics) {
    if (candidate.metric == rule.metric) m = &candidate;
  }
  LOCO_DEMAND(m != nullptr, "metric_worse: " + rule.metric + " was not compared");
  // A mean or interval that overflowed (values near 1e308 sum to infinity) proves nothing either way: a failure,
  // never a "better".
  for (const std::optional<double>& v : {m->mean_a, m->mean_b, m->mean_difference, m->ci_low, m->ci_high}) {
    if (v && !std::isfinite(*v)) {
      check.result = CheckResult::kFail;
      check.message = rule.metric + ": a mean or interval over the " + std::to_string(m->n) +
                      " pairs is not a finite number (values too large to average): the comparison is invalid";
      return check;
    }
  }
  if (!m->ci_low || !m->ci_high) {
    check.result = CheckResult::kNotApplicable;
    check.message = rule.metric + ": " + std::to_string(m->n) + " pairs with values, the test needs 2";
    return check;
  }
  // Worsening in the metric's direction: the difference itself for lower-is-better metrics, its negative otherwise.
  const double sign = m->better == metrics::Better::kLower ? 1.0 : -1.0;
  const double worse_by = sign * *m->mean_difference;
  const bool large = worse_by > rule.magnitude, significant = m->verdict == "worse";
  check.result = large && significant ? CheckResult::kFail : CheckResult::kPass;
  check.message = rule.metric + " " + FormatSignificant(*m->mean_a) + " -> " + FormatSignificant(*m->mean_b) +
                  " over " + std::to_string(m->n) + " pairs: B - A = " + Signed(*m->mean_difference) + " [" +
                  Signed(*m->ci_low) + ", " + Signed(*m->ci_high) + "], worse by " + Signed(worse_by) +
                  (large ? " > " : " <= ") + FormatSignificant(rule.magnitude) +
                  (significant ? "" : " (not significantly worse)");
  ApplyPower(&check, (*m->ci_high - *m->ci_low) / 2.0, rule.magnitude);
  return check;
}

GateCheck ThresholdCheck(const GateRule& rule, const ThresholdComparison& t) {
  const std::string axis = t.axis == "difficulty" ? "" : "/" + t.axis + "@" + FormatNumber(t.at_difficulty);
  GateCheck check{rule.text, rule.kind, t.robot + "/" + t.policy + "/" + t.terrain_type + axis + "/" + t.command,
                  CheckResult::kPass, "", std::nullopt};
  double drop = t.drop, unit_scale = 1.0;  // unit_scale: the rule's unit per difficulty
  std::string unit = " difficulty";
  if (rule.metric.empty() && t.axis != "difficulty") {
    check.result = CheckResult::kNotApplicable;
    check.message = "a sweep of " + t.axis + ", not of difficulty (threshold_drop:" + t.axis + "=X gates it)";
    return check;
  }
  if (!rule.metric.empty()) {
    const auto swept = std::find_if(t.per_difficulty.begin(), t.per_difficulty.end(),
                                    [&rule](const auto& p) { return p.first == rule.metric; });
    if (swept == t.per_difficulty.end()) {
      check.result = CheckResult::kNotApplicable;
      check.message = t.terrain_type + " does not sweep " + rule.metric;
      return check;
    }
    unit_scale = swept->second;
    drop *= unit_scale;
    unit = " " + rule.metric;
  }
  const bool large = drop > rule.magnitude;
  check.result = large && t.significant ? CheckResult::kFail : CheckResult::kPass;
  check.message = "50 % threshold " + ThresholdBoundsText(t.a) + " -> " + ThresholdBoundsText(t.b) + " (drop " +
                  Signed(drop) + unit + (large ? " > " : " <= ") + FormatSignificant(rule.magnitude) + ")" +
                  (t.significant ? "" : ", intervals overlap");
  ApplyPower(&check, std::abs(unit_scale) * ((t.a.point - t.a.lower) + (t.b.upper - t.b.point)), rule.magnitude);
  return check;
}

GateCheck ErrorCheck(const CellComparison& c) {
  GateCheck check{"no_errors", RuleKind::kNoErrors, CellLabel(c.key), CheckResult::kPass, "", std::nullopt};
  const bool errors = c.errors_a > 0 || c.errors_b > 0;
  check.result = errors ? CheckResult::kFail : CheckResult::kPass;
  check.message = std::to_string(c.errors_a) + " error episodes in A, " + std::to_string(c.errors_b) + " in B" +
                  (errors ? ": their pairs were left out, the comparison of this cell is incomplete" : "");
  return check;
}

}  // namespace

std::string_view ToString(RuleKind kind) {
  switch (kind) {
    case RuleKind::kSuccessDrop:
      return "success_drop";
    case RuleKind::kThresholdDrop:
      return "threshold_drop";
    case RuleKind::kMetricWorse:
      return "metric_worse";
    case RuleKind::kNoErrors:
      return "no_errors";
  }
  return "no_errors";
}

std::string_view ToString(CheckResult result) {
  switch (result) {
    case CheckResult::kPass:
      return "pass";
    case CheckResult::kFail:
      return "fail";
    case CheckResult::kNotApplicable:
      return "n/a";
    case CheckResult::kUnderpowered:
      return "underpowered";
  }
  return "n/a";
}

std::string ThresholdBoundsText(const ThresholdBounds& b) {
  const auto end = [](double v) {
    return std::isfinite(v) ? FormatSignificant(v) : std::string(v < 0 ? "-inf" : "inf");
  };
  std::string point = FormatSignificant(b.point);
  if (!b.threshold.difficulty) point = std::string(metrics::ToString(b.threshold.status)) + " " + point;
  return point + " [" + end(b.lower) + ", " + end(b.upper) + "]";
}

std::string KnownMetricNames(const metrics::MetricRegistry& registry) {
  std::string names;
  for (const metrics::MetricInfo& m : registry.metrics()) names += (names.empty() ? "" : ", ") + m.name;
  return names + " (tracking errors also per command segment, NAME.seg<k>)";
}

std::string CellLabel(const AggregateKey& key) {
  const std::string sweep = key.sweep.empty() ? "" : "/" + key.sweep.parameter + "=" + FormatNumber(key.sweep.value);
  return key.robot + "/" + key.policy + "/" + key.terrain_type + "@" + FormatNumber(key.difficulty) + sweep + "/" +
         key.command;
}

GateRule ParseGateRule(std::string_view text, const metrics::MetricRegistry& registry) {
  const size_t eq = text.find('=');
  if (eq == std::string_view::npos) {
    BadRule(text,
            "expected KIND=MAGNITUDE (success_drop=0.1, threshold_drop=0.1, threshold_drop:PARAM=0.01, "
            "metric_worse:METRIC=0.05)");
  }
  const std::string_view head = text.substr(0, eq);
  GateRule rule;
  rule.text = std::string(text);
  const size_t colon = head.find(':');
  const std::string_view kind = head.substr(0, colon);
  if (kind == "success_drop") {
    rule.kind = RuleKind::kSuccessDrop;
  } else if (kind == "threshold_drop") {
    rule.kind = RuleKind::kThresholdDrop;
  } else if (kind == "metric_worse") {
    rule.kind = RuleKind::kMetricWorse;
  } else {
    BadRule(text, "unknown rule '" + std::string(kind) + "'; rules: success_drop, threshold_drop, metric_worse:METRIC");
  }
  if (rule.kind == RuleKind::kMetricWorse) {
    if (colon == std::string_view::npos || colon + 1 == head.size())
      BadRule(text, "metric_worse needs a metric: metric_worse:METRIC=X");
    rule.metric = std::string(head.substr(colon + 1));
    const metrics::MetricInfo* info = registry.Find(rule.metric);
    if (info == nullptr) BadRule(text, "unknown metric '" + rule.metric + "'; known: " + KnownMetricNames(registry));
    if (info->better == metrics::Better::kNeither) {
      BadRule(text, rule.metric + " has no better direction; compare it with --metric instead");
    }
  } else if (rule.kind == RuleKind::kThresholdDrop && colon != std::string_view::npos) {
    // A swept terrain parameter (terrains know their names; the comparison checks that a curve sweeps it).
    rule.metric = std::string(head.substr(colon + 1));
    if (rule.metric.empty()) BadRule(text, "threshold_drop:PARAM=X needs a terrain parameter (step_height_m)");
  } else if (colon != std::string_view::npos) {
    BadRule(text, std::string(kind) + " takes no metric");
  }
  rule.magnitude = ParseMagnitude(text, text.substr(eq + 1));
  return rule;
}

std::vector<GateRule> DefaultGateRules(const metrics::MetricRegistry& registry) {
  std::vector<GateRule> rules;
  for (const char* text : {"success_drop=0.1", "threshold_drop=0.1", "metric_worse:lin_vel_error_mps=0.05",
                           "metric_worse:yaw_rate_error_radps=0.1"}) {
    rules.push_back(ParseGateRule(text, registry));
  }
  return rules;
}

bool GatePassed(const std::vector<GateCheck>& checks, bool allow_underpowered) {
  for (const GateCheck& c : checks) {
    if (c.result == CheckResult::kFail) return false;
    if (c.result == CheckResult::kUnderpowered && !allow_underpowered) return false;
  }
  return true;
}

int MinimumDiscordantPairs() {
  static const int pairs = [] {  // a constant of the level: worked out once
    int d = 1;
    while (metrics::McNemarExactPValue(d, 0) >= kAlpha) ++d;
    return d;
  }();
  return pairs;
}

std::vector<GateCheck> EvaluateGate(const Comparison& comparison, const std::vector<GateRule>& rules) {
  std::vector<GateCheck> checks;
  for (const CellComparison& c : comparison.cells) checks.push_back(ErrorCheck(c));
  for (const GateRule& rule : rules) {
    if (rule.kind == RuleKind::kThresholdDrop) {
      for (const ThresholdComparison& t : comparison.thresholds) checks.push_back(ThresholdCheck(rule, t));
      continue;
    }
    for (const CellComparison& c : comparison.cells) {
      checks.push_back(rule.kind == RuleKind::kSuccessDrop ? SuccessCheck(rule, c) : MetricCheck(rule, c));
    }
  }
  return checks;
}

}  // namespace locobench::reports
