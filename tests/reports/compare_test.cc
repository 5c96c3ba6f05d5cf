// The paired comparison (reports/compare.h) against hand computations.
#include "reports/compare.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"
#include "paired_episodes.h"

namespace locobench::reports {
namespace {

using testing::Append;
using testing::EpisodeSketch;
using testing::MakeCell;
using testing::MakeEpisode;
using testing::MakeSweep;

Comparison Compare(const std::vector<EpisodeRow>& a, const std::vector<EpisodeRow>& b,
                   const std::vector<std::string>& metric_names = {}) {
  return CompareEpisodes({"A", &a, ""}, {"B", &b, ""}, metric_names);
}

TEST(Compare, SuccessIsPairedByIdWithMcNemar) {
  // 10 seeds; A: all succeed; B: seeds 0–5 fail. Discordant pairs: 6 A-only, 0 B-only → p = 2 · (1/2)^6 = 0.03125.
  const Comparison c = Compare(MakeCell(10, 0), MakeCell(10, 6));
  ASSERT_EQ(c.cells.size(), 1u);
  const SuccessComparison& s = c.cells[0].success;
  EXPECT_EQ(s.n, 10);
  EXPECT_EQ(s.successes_a, 10);
  EXPECT_EQ(s.successes_b, 4);
  EXPECT_EQ(s.a_only, 6);
  EXPECT_EQ(s.b_only, 0);
  EXPECT_DOUBLE_EQ(*s.drop, 0.6);
  EXPECT_DOUBLE_EQ(s.p_value, 0.03125);
  EXPECT_EQ(c.pairs(), 10);
}

TEST(Compare, PairingIsBySeedNotByRate) {
  // Both succeed 5 of 10, but on opposite seeds: A fails 0–4, B fails 5–9. Same rate, yet 10 discordant pairs 5/5:
  // p = min(1, 2 · P(X ≤ 5 | n = 10)) = 1. Pairing sees the swap; the rate alone does not.
  std::vector<EpisodeRow> b = MakeCell(10, 0);
  for (int s = 5; s < 10; ++s)
    b[s] = MakeEpisode(EpisodeSketch{.seed = static_cast<std::uint64_t>(s), .success = false});
  const SuccessComparison s = Compare(MakeCell(10, 5), b).cells[0].success;
  EXPECT_EQ(s.a_only, 5);
  EXPECT_EQ(s.b_only, 5);
  EXPECT_DOUBLE_EQ(*s.drop, 0.0);
  EXPECT_DOUBLE_EQ(s.p_value, 1.0);
}

TEST(Compare, MetricsAsPairedDifferencesWithATInterval) {
  // Per-seed velocity errors of A: 0.2, 0.5, 0.3, 0.9 (large spread between seeds); B adds 0.10, 0.12, 0.14, 0.16.
  // Differences: mean 0.13, s = 0.0258199 (stdev), t(0.975, 3) = 3.1824 → 0.13 ± 3.1824 · 0.0258199 / 2 =
  // [0.088915, 0.171085] (Python statistics.stdev); excludes 0 → worse. The unpaired intervals of the two means
  // overlap widely (the seed spread is ±0.3): only pairing sees the change.
  const double base[] = {0.2, 0.5, 0.3, 0.9}, added[] = {0.10, 0.12, 0.14, 0.16};
  std::vector<EpisodeRow> a, b;
  for (int s = 0; s < 4; ++s) {
    EpisodeSketch e{.seed = static_cast<std::uint64_t>(s)};
    e.metrics = {{"lin_vel_error_mps", base[s]}, {"progress_ratio", 1.0 - 0.1 * s}};
    a.push_back(MakeEpisode(e));
    e.metrics = {{"lin_vel_error_mps", base[s] + added[s]}, {"progress_ratio", 1.0 - 0.1 * s}};
    b.push_back(MakeEpisode(e));
  }
  const Comparison c = Compare(a, b, {"lin_vel_error_mps", "progress_ratio", "foot_slip_mps"});
  ASSERT_EQ(c.cells.size(), 1u);
  const std::vector<MetricComparison>& m = c.cells[0].metrics;
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m[0].metric, "lin_vel_error_mps");
  EXPECT_EQ(m[0].n, 4);
  EXPECT_NEAR(*m[0].mean_a, 0.475, 1e-12);
  EXPECT_NEAR(*m[0].mean_b, 0.605, 1e-12);
  EXPECT_NEAR(*m[0].mean_difference, 0.13, 1e-12);
  EXPECT_NEAR(*m[0].ci_low, 0.088915, 1e-5);
  EXPECT_NEAR(*m[0].ci_high, 0.171085, 1e-5);
  EXPECT_EQ(m[0].verdict, "worse");
  EXPECT_EQ(m[1].verdict, "same");  // identical: every difference 0, the interval [0, 0] contains 0
  EXPECT_DOUBLE_EQ(*m[1].ci_low, 0.0);
  EXPECT_EQ(m[2].n, 0);  // no values
  EXPECT_EQ(m[2].verdict, "n/a");
}

TEST(Compare, HigherIsBetterMetricsTurnTheVerdict) {
  // progress_ratio falls by 0.2 on every seed: the interval is [−0.2, −0.2] (no spread), below 0 → worse.
  std::vector<EpisodeRow> a, b;
  for (int s = 0; s < 3; ++s) {
    EpisodeSketch e{.seed = static_cast<std::uint64_t>(s)};
    e.metrics = {{"progress_ratio", 0.9}, {"distance_m", 4.0}};
    a.push_back(MakeEpisode(e));
    e.metrics = {{"progress_ratio", 0.7}, {"distance_m", 3.0}};
    b.push_back(MakeEpisode(e));
  }
  const Comparison c = Compare(a, b, {"progress_ratio", "distance_m"});
  EXPECT_EQ(c.cells[0].metrics[0].verdict, "worse");
  EXPECT_NEAR(*c.cells[0].metrics[0].mean_difference, -0.2, 1e-12);
  EXPECT_EQ(c.cells[0].metrics[1].verdict, "changed");  // distance_m has no better direction
}

TEST(Compare, DifferencesOfAFractionStayWithinPlusMinusOne) {
  // fell on 3 seeds: A 1, 1, 0; B 0, 0, 0 → d = −1, −1, 0: mean −2/3, s = 0.57735, t(0.975, 2) = 4.3027,
  // −0.6667 ± 4.3027 · 0.57735/√3 = [−2.101, 0.768]; a difference of two fractions lies in [−1, 1].
  std::vector<EpisodeRow> a = MakeCell(3, 2), b = MakeCell(3, 0);
  const MetricComparison fell = Compare(a, b, {"fell"}).cells[0].metrics[0];
  EXPECT_NEAR(*fell.mean_difference, -2.0 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(*fell.ci_low, -1.0);
  EXPECT_NEAR(*fell.ci_high, 0.768, 1e-3);
  EXPECT_EQ(fell.verdict, "same");
}

TEST(Compare, ErrorAndLeftTerrainEpisodesAreLeftOutAndCounted) {
  std::vector<EpisodeRow> b = MakeCell(4, 0);
  b[1] = MakeEpisode(EpisodeSketch{.seed = 1, .status = EpisodeStatus::kError});
  b[2].status = EpisodeStatus::kDiverged;  // a failure
  b[2].metrics["success"] = metrics::MetricValue::Of(0.0);
  b[3].status = EpisodeStatus::kLeftTerrain;  // neither a fall nor a success
  b[3].metrics["success"] = metrics::MetricValue::Of(0.0);
  const Comparison c = Compare(MakeCell(4, 0), b, {"fell"});
  const CellComparison& cell = c.cells[0];
  EXPECT_EQ(cell.pairs, 4);
  EXPECT_EQ(cell.errors_a, 0);
  EXPECT_EQ(cell.errors_b, 1);
  EXPECT_EQ(cell.unscored, 1);
  EXPECT_EQ(cell.success.n, 2);       // seeds 0 and 2
  EXPECT_EQ(cell.success.a_only, 1);  // the diverged one
  EXPECT_EQ(cell.metrics[0].n, 2);    // the metrics leave out the same pairs
}

TEST(Compare, UnpairedEpisodesAndCellsAreReported) {
  std::vector<EpisodeRow> a = MakeCell(3, 0);
  std::vector<EpisodeRow> b = MakeCell(2, 0);                // seed 2 missing in B
  Append(&a, MakeCell(2, 0, "builtin:trot", 0.0, "rough"));  // a cell only A has
  Append(&b, MakeCell(2, 0, "builtin:trot", 0.0, "slope"));  // and one only B has
  const Comparison c = Compare(a, b);
  ASSERT_EQ(c.cells.size(), 1u);
  EXPECT_EQ(c.cells[0].pairs, 2);
  ASSERT_EQ(c.only_in_a.size(), 1u);
  EXPECT_EQ(c.only_in_a[0].terrain_type, "rough");
  ASSERT_EQ(c.only_in_b.size(), 1u);
  EXPECT_EQ(c.only_in_b[0].terrain_type, "slope");
  EXPECT_EQ(c.unpaired_a.size(), 3u);  // seed 2 of flat, both rough
  EXPECT_EQ(c.unpaired_a[0], "go1/builtin:trot/flat@0/forward/seed2");
  EXPECT_EQ(c.unpaired_b.size(), 2u);
}

TEST(Compare, TwoPoliciesOfOneResultsArePairedBySeed) {
  // One results list with both policies; P never fails, Q fails seeds 0–6 of 10.
  std::vector<EpisodeRow> all = MakeCell(10, 0, "P");
  Append(&all, MakeCell(10, 7, "Q"));
  Append(&all, MakeCell(2, 0, "R"));  // a third policy takes no part
  const Comparison c = CompareEpisodes({"dir (P)", &all, "P"}, {"dir (Q)", &all, "Q"}, {});
  ASSERT_EQ(c.cells.size(), 1u);
  EXPECT_EQ(c.cells[0].key.policy, "P vs Q");
  EXPECT_EQ(c.cells[0].success.a_only, 7);
  EXPECT_DOUBLE_EQ(c.cells[0].success.p_value, 2.0 / 128.0);  // 2 · (1/2)^7
  EXPECT_TRUE(c.unpaired_a.empty());
  EXPECT_TRUE(c.unpaired_b.empty());
}

TEST(Compare, RepeatedIdsCannotBePaired) {
  std::vector<EpisodeRow> a = MakeCell(2, 0);
  a.push_back(a[0]);
  try {
    Compare(a, MakeCell(2, 0));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "A: episodes: episode id go1/builtin:trot/flat@0/forward/seed0 appears twice: the results "
                 "cannot be paired");
  }
}

TEST(Compare, ThresholdsWithTheirIntervals) {
  // Stairs at d = 0, 0.5, 1 with 10 seeds. A succeeds 10, 10, 0 → r crosses 0.5 between 0.5 and 1:
  // d* = 0.5 + (1 − 0.5)/(1 − 0) · 0.5 = 0.75. Wilson(10/10) = [0.72247, 1], Wilson(0/10) = [0, 0.27753]:
  // lower curve crosses at 0.5 + (0.72247 − 0.5)/0.72247 · 0.5 = 0.65396, upper at 0.5 + 0.5/0.72247 · 0.5 = 0.84604.
  // B succeeds 10, 0, 0: d* = 0.25 [0.15396, 0.34604]. B's interval lies below A's: a significant drop of 0.5.
  // C succeeds 10, 7, 0: d* = 0.5 + (0.7 − 0.5)/0.7 · 0.5 = 0.642857, interval [0.341533, 0.819037] (the same
  // construction in a short Python script): it overlaps A's, so the drop of 0.107 is not significant.
  const Comparison ab = Compare(MakeSweep({0, 0, 10}), MakeSweep({0, 10, 10}));
  ASSERT_EQ(ab.thresholds.size(), 1u);
  const ThresholdComparison& t = ab.thresholds[0];
  EXPECT_EQ(t.terrain_type, "stairs");
  EXPECT_DOUBLE_EQ(t.a.point, 0.75);
  EXPECT_NEAR(t.a.lower, 0.653964, 1e-6);
  EXPECT_NEAR(t.a.upper, 0.846036, 1e-6);
  EXPECT_DOUBLE_EQ(t.b.point, 0.25);
  EXPECT_NEAR(t.b.upper, 0.346036, 1e-6);
  EXPECT_DOUBLE_EQ(t.drop, 0.5);
  EXPECT_TRUE(t.significant);

  const Comparison ac = Compare(MakeSweep({0, 0, 10}), MakeSweep({0, 3, 10}));
  EXPECT_NEAR(ac.thresholds[0].b.point, 0.642857, 1e-6);
  EXPECT_NEAR(ac.thresholds[0].b.lower, 0.341533, 1e-6);
  EXPECT_NEAR(ac.thresholds[0].b.upper, 0.819037, 1e-6);
  EXPECT_FALSE(ac.thresholds[0].significant);
}

// ThresholdsWithTheirIntervals' curves as sweeps: risers 0.05 + 0.18 d (harder when higher) give the same crossing in
// metres; friction 1 − d (harder when lower) the mirror image, with the drop still positive when B is worse.
TEST(Compare, ThresholdsAlongSweepsInTheParametersUnits) {
  const auto riser = [](double d) { return 0.05 + 0.18 * d; };
  const Comparison stairs = Compare(testing::AsSweep(MakeSweep({0, 0, 10}), "step_height_m", riser),
                                    testing::AsSweep(MakeSweep({0, 10, 10}), "step_height_m", riser));
  ASSERT_EQ(stairs.thresholds.size(), 1u);
  EXPECT_EQ(stairs.thresholds[0].axis, "step_height_m");
  EXPECT_NEAR(stairs.thresholds[0].a.point, 0.05 + 0.18 * 0.75, 1e-12);
  EXPECT_NEAR(stairs.thresholds[0].b.upper, 0.05 + 0.18 * 0.346036, 1e-6);
  EXPECT_NEAR(stairs.thresholds[0].drop, 0.18 * 0.5, 1e-12);
  EXPECT_TRUE(stairs.thresholds[0].significant);
  EXPECT_EQ(stairs.thresholds[0].per_difficulty, (std::vector<std::pair<std::string, double>>{{"step_height_m", 1.0}}));

  const auto friction = [](double d) { return 1.0 - d; };
  const Comparison grip = Compare(testing::AsSweep(MakeSweep({0, 0, 10}), "friction", friction),
                                  testing::AsSweep(MakeSweep({0, 10, 10}), "friction", friction));
  ASSERT_EQ(grip.thresholds.size(), 1u);
  const ThresholdComparison& t = grip.thresholds[0];
  EXPECT_EQ(t.axis, "friction");
  // A walks down to friction 0.25 [0.154, 0.346]; B needs 0.75 [0.654, 0.846]: worse by 0.5, significantly.
  EXPECT_NEAR(t.a.point, 0.25, 1e-12);
  EXPECT_NEAR(t.a.lower, 0.153964, 1e-6);
  EXPECT_NEAR(t.a.upper, 0.346036, 1e-6);
  EXPECT_NEAR(t.b.point, 0.75, 1e-12);
  EXPECT_NEAR(t.b.lower, 0.653964, 1e-6);
  EXPECT_NEAR(t.drop, 0.5, 1e-12);
  EXPECT_TRUE(t.significant);
  const Comparison better = Compare(testing::AsSweep(MakeSweep({0, 10, 10}), "friction", friction),
                                    testing::AsSweep(MakeSweep({0, 0, 10}), "friction", friction));
  EXPECT_NEAR(better.thresholds[0].drop, -0.5, 1e-12);
  EXPECT_FALSE(better.thresholds[0].significant);
}

TEST(Compare, ThresholdsBeyondTheTestedRangeAreBoundedConservatively) {
  // A never falls below 50 % (10/10 at every difficulty): above the range; its Wilson lower curve (0.72247) never
  // crosses either, so its lower end counts as the hardest tested difficulty, 1. B fails everything (0/10): below the
  // range; its Wilson upper curve (0.27753) is below 50 % at once, so its upper end counts as the easiest, 0.
  const Comparison c = Compare(MakeSweep({0, 0, 0}), MakeSweep({10, 10, 10}));
  ASSERT_EQ(c.thresholds.size(), 1u);
  const ThresholdComparison& t = c.thresholds[0];
  EXPECT_EQ(t.a.threshold.status, metrics::ThresholdStatus::kAboveRange);
  EXPECT_DOUBLE_EQ(t.a.point, 1.0);
  EXPECT_DOUBLE_EQ(t.a.lower, 1.0);
  EXPECT_TRUE(std::isinf(t.a.upper) && t.a.upper > 0);
  EXPECT_EQ(t.b.threshold.status, metrics::ThresholdStatus::kBelowRange);
  EXPECT_DOUBLE_EQ(t.b.point, 0.0);
  EXPECT_DOUBLE_EQ(t.b.upper, 0.0);
  EXPECT_TRUE(std::isinf(t.b.lower) && t.b.lower < 0);
  EXPECT_DOUBLE_EQ(t.drop, 1.0);
  EXPECT_TRUE(t.significant);
  // The same curve on both sides: no drop, and an interval does not lie below itself.
  const Comparison same = Compare(MakeSweep({0, 0, 10}), MakeSweep({0, 0, 10}));
  EXPECT_DOUBLE_EQ(same.thresholds[0].drop, 0.0);
  EXPECT_FALSE(same.thresholds[0].significant);
}

}  // namespace
}  // namespace locobench::reports
