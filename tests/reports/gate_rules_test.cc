// The gate's rules (reports/gate_rules.h): parsing, validation, and each rule on both sides of its magnitude.
#include "reports/gate_rules.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "common/error.h"
#include "paired_episodes.h"

namespace locobench::reports {
namespace {

using testing::EpisodeSketch;
using testing::MakeCell;
using testing::MakeEpisode;
using testing::MakeSweep;

const metrics::MetricRegistry& Registry() {
  static const metrics::MetricRegistry registry = metrics::MakeDefaultMetricRegistry();
  return registry;
}

GateRule Rule(const std::string& text) { return ParseGateRule(text, Registry()); }

std::string ParseError(const std::string& text) {
  try {
    Rule(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

// The results of the checks of one rule, in cell order.
std::vector<CheckResult> Results(const std::vector<GateCheck>& checks, const std::string& rule) {
  std::vector<CheckResult> out;
  for (const GateCheck& c : checks) {
    if (c.rule == rule) out.push_back(c.result);
  }
  return out;
}

using R = CheckResult;

TEST(GateRules, ParsesTheThreeKinds) {
  const GateRule s = Rule("success_drop=0.1");
  EXPECT_EQ(s.kind, RuleKind::kSuccessDrop);
  EXPECT_DOUBLE_EQ(s.magnitude, 0.1);
  const GateRule t = Rule("threshold_drop=0");
  EXPECT_EQ(t.kind, RuleKind::kThresholdDrop);
  EXPECT_DOUBLE_EQ(t.magnitude, 0.0);
  EXPECT_EQ(t.metric, "");
  EXPECT_EQ(Rule("threshold_drop:step_height_m=0.01").metric, "step_height_m");
  const GateRule m = Rule("metric_worse:foot_clearance_m.FL=0.005");
  EXPECT_EQ(m.kind, RuleKind::kMetricWorse);
  EXPECT_EQ(m.metric, "foot_clearance_m.FL");
  EXPECT_DOUBLE_EQ(m.magnitude, 0.005);
  EXPECT_EQ(m.text, "metric_worse:foot_clearance_m.FL=0.005");
  EXPECT_EQ(Rule("metric_worse:lin_vel_error_mps.seg2=1e-2").metric, "lin_vel_error_mps.seg2");
  EXPECT_EQ(DefaultGateRules(Registry()).size(), 4u);
}

TEST(GateRules, BadRulesNameWhatIsWrong) {
  EXPECT_EQ(ParseError("succes_drop=0.1"),
            "--fail-on: 'succes_drop=0.1': unknown rule 'succes_drop'; rules: success_drop, threshold_drop, "
            "metric_worse:METRIC");
  EXPECT_EQ(ParseError("success_drop"),
            "--fail-on: 'success_drop': expected KIND=MAGNITUDE (success_drop=0.1, "
            "threshold_drop=0.1, threshold_drop:PARAM=0.01, metric_worse:METRIC=0.05)");
  EXPECT_EQ(ParseError("success_drop=ten"), "--fail-on: 'success_drop=ten': the magnitude must be a number, got 'ten'");
  EXPECT_EQ(ParseError("success_drop="), "--fail-on: 'success_drop=': the magnitude must be a number, got ''");
  EXPECT_EQ(ParseError("success_drop=-0.1"),
            "--fail-on: 'success_drop=-0.1': the magnitude must be a finite number >= 0, got -0.1");
  EXPECT_EQ(ParseError("success_drop=inf"),
            "--fail-on: 'success_drop=inf': the magnitude must be a finite number >= 0, got inf");
  EXPECT_EQ(ParseError("threshold_drop=0.01 m"),
            "--fail-on: 'threshold_drop=0.01 m': the magnitude must be a plain number in the rule's unit "
            "(threshold_drop: difficulty, threshold_drop:PARAM: PARAM's, metric_worse:METRIC: METRIC's), got '0.01 m'");
  EXPECT_EQ(ParseError("threshold_drop:=0.01"),
            "--fail-on: 'threshold_drop:=0.01': threshold_drop:PARAM=X needs a terrain parameter (step_height_m)");
  EXPECT_EQ(ParseError("success_drop:fell=0.1"), "--fail-on: 'success_drop:fell=0.1': success_drop takes no metric");
  EXPECT_EQ(ParseError("metric_worse=0.1"),
            "--fail-on: 'metric_worse=0.1': metric_worse needs a metric: metric_worse:METRIC=X");
  const std::string unknown = ParseError("metric_worse:vel_error_xy=0.02");
  EXPECT_EQ(unknown.rfind("--fail-on: 'metric_worse:vel_error_xy=0.02': unknown metric 'vel_error_xy'; known: "
                          "lin_vel_error_mps, lin_vel_error_rms_mps,",
                          0),
            0u)
      << unknown;
  EXPECT_EQ(ParseError("metric_worse:distance_m=1"),
            "--fail-on: 'metric_worse:distance_m=1': distance_m has no better direction; compare it with --metric "
            "instead");
}

TEST(GateRules, SuccessDropOnBothSidesOfItsMagnitude) {
  // Cell flat: 10 → 4 of 10 (drop 0.6, p = 0.03125). Cell rough: 10 → 5 of 10 (drop 0.5, p = 0.0625: not
  // significant at 5 %, whatever the magnitude).
  std::vector<EpisodeRow> a = MakeCell(10, 0), b = MakeCell(10, 6);
  testing::Append(&a, MakeCell(10, 0, "builtin:trot", 0.0, "rough"));
  testing::Append(&b, MakeCell(10, 5, "builtin:trot", 0.0, "rough"));
  const Comparison c = CompareEpisodes({"A", &a, ""}, {"B", &b, ""}, {});
  ASSERT_EQ(c.cells.size(), 2u);  // flat, rough (key order)
  const std::vector<GateCheck> checks =
      EvaluateGate(c, {Rule("success_drop=0.5"), Rule("success_drop=0.6"), Rule("success_drop=0")});
  // 10 pairs detect a drop of 6/10 at best: rough's pass at 0.5 (and at 0) cannot tell.
  EXPECT_EQ(Results(checks, "success_drop=0.5"), (std::vector<R>{R::kFail, R::kUnderpowered}));
  // A drop of 0.6 is a drop of "0.6 or more"; 10 pairs can detect it, so rough's pass is a pass.
  EXPECT_EQ(Results(checks, "success_drop=0.6"), (std::vector<R>{R::kFail, R::kPass}));
  EXPECT_EQ(Results(checks, "success_drop=0"), (std::vector<R>{R::kFail, R::kUnderpowered}));
  EXPECT_FALSE(GatePassed(checks));
  EXPECT_EQ(checks[2].message,
            "success 1.00 -> 0.400 over 10 pairs (drop 0.600 >= 0.500), McNemar p = 0.0313 on 6/0 discordant pairs; "
            "detects >= 0.600");
  EXPECT_EQ(checks[2].detectable, 0.6);
  EXPECT_FALSE(GatePassed(EvaluateGate(c, {Rule("success_drop=0.6")})));
  EXPECT_TRUE(GatePassed(EvaluateGate(c, {Rule("success_drop=0.7")})));
}

// The case: 5 seeds, success 100 % → 0 %, p = 0.0625. McNemar cannot reach p < 0.05 with fewer than 6
// discordant pairs, so success_drop=0.1 cannot tell: underpowered, a gate failure unless allowed. 30 pairs detect
// any drop of 0.2 or more.
TEST(GateRules, ARuleThatCannotDetectItsMagnitudeIsUnderpowered) {
  EXPECT_EQ(MinimumDiscordantPairs(), 6);
  std::vector<EpisodeRow> a = MakeCell(5, 0), b = MakeCell(5, 5);
  const Comparison c = CompareEpisodes({"A", &a, ""}, {"B", &b, ""}, {});
  const std::vector<GateCheck> checks = EvaluateGate(c, {Rule("success_drop=0.1")});
  EXPECT_EQ(Results(checks, "success_drop=0.1"), std::vector<R>{R::kUnderpowered});
  EXPECT_NE(checks.back().message.find("detects >= none, more than the rule's 0.100: underpowered"), std::string::npos)
      << checks.back().message;
  EXPECT_FALSE(GatePassed(checks));
  EXPECT_TRUE(GatePassed(checks, /*allow_underpowered=*/true));

  a = MakeCell(30, 0);
  b = MakeCell(30, 7);  // drop 0.233 > 0.2 on 7 discordant pairs: p = 0.0156
  const std::vector<GateCheck> thirty =
      EvaluateGate(CompareEpisodes({"A", &a, ""}, {"B", &b, ""}, {}), {Rule("success_drop=0.2")});
  EXPECT_EQ(Results(thirty, "success_drop=0.2"), std::vector<R>{R::kFail});
  EXPECT_NEAR(*thirty.back().detectable, 0.2, 1e-12);
}

TEST(GateRules, MetricWorseOnBothSidesOfItsMagnitude) {
  // Velocity error up by 0.10, 0.12, 0.14, 0.16 (mean 0.13, 95 % interval [0.0889, 0.1711]: significant);
  // foot_clearance_m (higher is better) down by 0.01 on each seed: worse by 0.01 exactly, interval [0.01, 0.01].
  const double added[] = {0.10, 0.12, 0.14, 0.16};
  std::vector<EpisodeRow> a, b;
  for (int s = 0; s < 4; ++s) {
    EpisodeSketch e{.seed = static_cast<std::uint64_t>(s)};
    e.metrics = {{"lin_vel_error_mps", 0.2 + 0.1 * s}, {"foot_clearance_m", 0.05}};
    a.push_back(MakeEpisode(e));
    e.metrics = {{"lin_vel_error_mps", 0.2 + 0.1 * s + added[s]}, {"foot_clearance_m", 0.04}};
    b.push_back(MakeEpisode(e));
  }
  const Comparison c = CompareEpisodes({"A", &a, ""}, {"B", &b, ""}, {"lin_vel_error_mps", "foot_clearance_m"});
  const std::vector<GateCheck> checks =
      EvaluateGate(c, {Rule("metric_worse:lin_vel_error_mps=0.12"), Rule("metric_worse:lin_vel_error_mps=0.14"),
                       Rule("metric_worse:foot_clearance_m=0.005"), Rule("metric_worse:foot_clearance_m=0.02")});
  EXPECT_EQ(Results(checks, "metric_worse:lin_vel_error_mps=0.12"), std::vector<R>{R::kFail});
  EXPECT_EQ(Results(checks, "metric_worse:lin_vel_error_mps=0.14"), std::vector<R>{R::kPass});
  EXPECT_EQ(Results(checks, "metric_worse:foot_clearance_m=0.005"), std::vector<R>{R::kFail});
  EXPECT_EQ(Results(checks, "metric_worse:foot_clearance_m=0.02"), std::vector<R>{R::kPass});
  // Better is never a regression: the reverse comparison does not fail at magnitude 0 (which no interval can
  // resolve: underpowered).
  const Comparison reverse = CompareEpisodes({"B", &b, ""}, {"A", &a, ""}, {"lin_vel_error_mps"});
  const std::vector<GateCheck> better = EvaluateGate(reverse, {Rule("metric_worse:lin_vel_error_mps=0")});
  EXPECT_EQ(Results(better, "metric_worse:lin_vel_error_mps=0"), std::vector<R>{R::kUnderpowered});
  EXPECT_TRUE(GatePassed(better, /*allow_underpowered=*/true));
  // The interval's half-width is what the check detects: 0.0411 here, under 0.12's magnitude.
  const auto check = std::find_if(checks.begin(), checks.end(),
                                  [](const GateCheck& k) { return k.rule == "metric_worse:lin_vel_error_mps=0.12"; });
  ASSERT_NE(check, checks.end());
  ASSERT_TRUE(check->detectable.has_value());
  EXPECT_NEAR(*check->detectable, (0.1711 - 0.0889) / 2.0, 1e-3);
}

TEST(GateRules, MetricWorseNeedsSignificance) {
  // Differences +0.3, −0.1, +0.2: mean 0.1333, but the interval (±0.52) contains 0: not a regression at any magnitude.
  const double da[] = {0.3, -0.1, 0.2};
  std::vector<EpisodeRow> a, b;
  for (int s = 0; s < 3; ++s) {
    EpisodeSketch e{.seed = static_cast<std::uint64_t>(s)};
    e.metrics = {{"lin_vel_error_mps", 0.5}};
    a.push_back(MakeEpisode(e));
    e.metrics = {{"lin_vel_error_mps", 0.5 + da[s]}};
    b.push_back(MakeEpisode(e));
  }
  const Comparison c = CompareEpisodes({"A", &a, ""}, {"B", &b, ""}, {"lin_vel_error_mps"});
  const std::vector<GateCheck> checks = EvaluateGate(c, {Rule("metric_worse:lin_vel_error_mps=0")});
  EXPECT_EQ(Results(checks, "metric_worse:lin_vel_error_mps=0"), std::vector<R>{R::kUnderpowered});
  EXPECT_NE(checks.back().message.find("(not significantly worse)"), std::string::npos) << checks.back().message;
  // Its ±0.52 interval cannot resolve a change of 0.5 either.
  EXPECT_EQ(
      Results(EvaluateGate(c, {Rule("metric_worse:lin_vel_error_mps=0.5")}), "metric_worse:lin_vel_error_mps=0.5"),
      std::vector<R>{R::kUnderpowered});
}

// Values near the largest double average to infinity: no verdict can come of that, so the check fails (it once
// passed as "better").
TEST(GateRules, NonFiniteMeansFailTheGate) {
  std::vector<EpisodeRow> a, b;
  for (int s = 0; s < 8; ++s) {
    EpisodeSketch e{.seed = static_cast<std::uint64_t>(s)};
    e.metrics = {{"lin_vel_error_mps", 1e308}};
    a.push_back(MakeEpisode(e));
    e.metrics = {{"lin_vel_error_mps", 0.05}};
    b.push_back(MakeEpisode(e));
  }
  const Comparison c = CompareEpisodes({"A", &a, ""}, {"B", &b, ""}, {"lin_vel_error_mps"});
  const std::vector<GateCheck> checks = EvaluateGate(c, {Rule("metric_worse:lin_vel_error_mps=0.05")});
  EXPECT_EQ(Results(checks, "metric_worse:lin_vel_error_mps=0.05"), std::vector<R>{R::kFail});
  EXPECT_NE(checks.back().message.find("is not a finite number"), std::string::npos) << checks.back().message;
  EXPECT_FALSE(GatePassed(checks, /*allow_underpowered=*/true));
}

TEST(GateRules, ThresholdDropOnBothSidesOfItsMagnitude) {
  // compare_test.cc works these out: 0.75 [0.654, 0.846] → 0.25 [0.154, 0.346] (drop 0.5, significant);
  // → 0.643 [0.342, 0.819] (drop 0.107, overlapping: never a failure).
  const std::vector<EpisodeRow> a = MakeSweep({0, 0, 10}), b = MakeSweep({0, 10, 10}), c = MakeSweep({0, 3, 10});
  const Comparison ab = CompareEpisodes({"A", &a, ""}, {"B", &b, ""}, {});
  EXPECT_EQ(Results(EvaluateGate(ab, {Rule("threshold_drop=0.4")}), "threshold_drop=0.4"), std::vector<R>{R::kFail});
  EXPECT_EQ(Results(EvaluateGate(ab, {Rule("threshold_drop=0.6")}), "threshold_drop=0.6"), std::vector<R>{R::kPass});
  const Comparison ac = CompareEpisodes({"A", &a, ""}, {"C", &c, ""}, {});
  const std::vector<GateCheck> checks = EvaluateGate(ac, {Rule("threshold_drop=0")});
  EXPECT_EQ(Results(checks, "threshold_drop=0"), std::vector<R>{R::kUnderpowered});
  EXPECT_EQ(checks.back().subject, "go1/builtin:trot/stairs/forward");
  EXPECT_NE(checks.back().message.find("intervals overlap"), std::string::npos) << checks.back().message;
}

TEST(GateRules, ThresholdDropInATerrainParameter) {
  // The sweep of ThresholdDropOnBothSidesOfItsMagnitude on stairs whose risers are 0.05 + 0.18 d m (legged_gym's
  // map): the drop of 0.5 in difficulty is 0.5 · 0.18 = 0.09 m.
  std::vector<EpisodeRow> a = MakeSweep({0, 0, 10}), b = MakeSweep({0, 10, 10});
  for (std::vector<EpisodeRow>* side : {&a, &b}) {
    for (EpisodeRow& e : *side) e.terrain_params = {{"step_height_m", 0.05 + 0.18 * e.difficulty}, {"tread_m", 0.3}};
  }
  const Comparison c = CompareEpisodes({"A", &a, ""}, {"B", &b, ""}, {});
  ASSERT_EQ(c.thresholds.size(), 1u);
  ASSERT_EQ(c.thresholds[0].per_difficulty.size(), 1u);  // tread_m does not change: not swept
  EXPECT_NEAR(c.thresholds[0].per_difficulty[0].second, 0.18, 1e-12);
  const std::vector<GateCheck> checks =
      EvaluateGate(c, {Rule("threshold_drop:step_height_m=0.08"), Rule("threshold_drop:step_height_m=0.10"),
                       Rule("threshold_drop:roughness_m=0")});
  EXPECT_EQ(Results(checks, "threshold_drop:step_height_m=0.08"), std::vector<R>{R::kFail});
  EXPECT_EQ(Results(checks, "threshold_drop:step_height_m=0.10"), std::vector<R>{R::kPass});
  EXPECT_EQ(Results(checks, "threshold_drop:roughness_m=0"), std::vector<R>{R::kNotApplicable});
  EXPECT_NE(checks[3].message.find("(drop +0.0900 step_height_m > 0.0800)"), std::string::npos) << checks[3].message;
  EXPECT_EQ(checks.back().message, "stairs does not sweep roughness_m");
}

// A sweep's threshold is gated in its parameter's unit; the plain (difficulty) rule does not apply to it.
TEST(GateRules, ThresholdDropAlongASweep) {
  const auto friction = [](double d) { return 1.0 - d; };  // compare_test.cc: 0.25 → 0.75, worse by 0.5
  const std::vector<EpisodeRow> a = testing::AsSweep(MakeSweep({0, 0, 10}), "friction", friction),
                                b = testing::AsSweep(MakeSweep({0, 10, 10}), "friction", friction);
  const Comparison c = CompareEpisodes({"A", &a, ""}, {"B", &b, ""}, {});
  const std::vector<GateCheck> checks = EvaluateGate(
      c, {Rule("threshold_drop=0.1"), Rule("threshold_drop:friction=0.4"), Rule("threshold_drop:friction=0.6")});
  EXPECT_EQ(Results(checks, "threshold_drop=0.1"), std::vector<R>{R::kNotApplicable});
  EXPECT_EQ(Results(checks, "threshold_drop:friction=0.4"), std::vector<R>{R::kFail});
  EXPECT_EQ(Results(checks, "threshold_drop:friction=0.6"), std::vector<R>{R::kPass});
  EXPECT_EQ(checks.back().subject, "go1/builtin:trot/stairs/friction@0/forward");
  for (const GateCheck& check : checks) {
    if (check.rule == "threshold_drop=0.1") {
      EXPECT_EQ(check.message, "a sweep of friction, not of difficulty (threshold_drop:friction=X gates it)");
    }
  }
}

TEST(GateRules, ErrorEpisodesFailTheirCell) {
  std::vector<EpisodeRow> b = MakeCell(3, 0);
  b[2] = MakeEpisode(EpisodeSketch{.seed = 2, .status = EpisodeStatus::kError});
  const std::vector<EpisodeRow> a = MakeCell(3, 0);
  const std::vector<GateCheck> checks = EvaluateGate(CompareEpisodes({"A", &a, ""}, {"B", &b, ""}, {}), {});
  ASSERT_EQ(checks.size(), 1u);  // no rules: only no_errors
  EXPECT_EQ(checks[0].rule, "no_errors");
  EXPECT_EQ(checks[0].result, R::kFail);
  EXPECT_EQ(checks[0].subject, "go1/builtin:trot/flat@0/forward");
  EXPECT_FALSE(GatePassed(checks));
  EXPECT_TRUE(GatePassed(EvaluateGate(CompareEpisodes({"A", &a, ""}, {"A", &a, ""}, {}), {})));
}

TEST(GateRules, ChecksWithoutDataAreNotApplicable) {
  // One seed: a metric test needs two pairs.
  EpisodeSketch e;
  e.metrics = {{"lin_vel_error_mps", 0.1}};
  const std::vector<EpisodeRow> a{MakeEpisode(e)};
  e.metrics = {{"lin_vel_error_mps", 0.9}};
  const std::vector<EpisodeRow> b{MakeEpisode(e)};
  const std::vector<GateCheck> checks = EvaluateGate(
      CompareEpisodes({"A", &a, ""}, {"B", &b, ""}, {"lin_vel_error_mps"}), {Rule("metric_worse:lin_vel_error_mps=0")});
  EXPECT_EQ(Results(checks, "metric_worse:lin_vel_error_mps=0"), std::vector<R>{R::kNotApplicable});
  EXPECT_TRUE(GatePassed(checks));
}

}  // namespace
}  // namespace locobench::reports
