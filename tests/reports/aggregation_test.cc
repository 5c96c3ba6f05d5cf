#include "reports/aggregation.h"

#include <gtest/gtest.h>

#include "metrics/statistics.h"
#include "reports/summary_md.h"
#include "sample_results.h"

namespace locobench::reports {
namespace {

TEST(Aggregation, CellsCountsAndSuccessRates) {
  const Results r = testing::MakeSweepResults();
  ASSERT_EQ(r.aggregates.size(), 3u);
  const AggregateRow& easy = r.aggregates[0];
  EXPECT_EQ(easy.key.difficulty, 0.0);
  EXPECT_EQ(easy.n_episodes, 4);
  EXPECT_EQ(easy.status_counts.at("completed"), 4);
  EXPECT_EQ(easy.success_rate.successes, 4);
  EXPECT_EQ(*easy.success_rate.lower, metrics::WilsonInterval(4, 4).lower);
  const AggregateRow& hard = r.aggregates[2];
  EXPECT_EQ(hard.n_episodes, 6);
  EXPECT_EQ(hard.status_counts.at("fell"), 4);
  EXPECT_EQ(hard.status_counts.at("diverged"), 1);
  EXPECT_EQ(hard.status_counts.at("error"), 1);
  EXPECT_EQ(hard.success_rate.n, 5);  // error episode left out
  EXPECT_EQ(hard.success_rate.successes, 0);
  // Falls at 3.4, 3.8, 4.2, 4.6 s (+ the diverged copy of the last): time_to_fall_s over 5 scored episodes.
  const metrics::MetricSummary& fall = hard.metrics.at("time_to_fall_s");
  EXPECT_EQ(fall.n + fall.n_missing, 5);
  EXPECT_NEAR(*r.aggregates[1].metrics.at("time_to_fall_s").mean, (3.4 + 3.8) / 2.0, 1e-9);
}

// A cell whose seeds gave the same episode, metric for metric, is flagged; one that differs anywhere, a lone
// episode or a cell with an error episode is not; summary.md says which cells.
TEST(Aggregation, CellsWhoseSeedsAllGaveTheSameEpisodeAreFlagged) {
  Results r = testing::MakeSweepResults();
  std::vector<EpisodeRow> easy;
  for (const EpisodeRow& e : r.episodes) {
    if (e.difficulty == 0.0) easy.push_back(e);
  }
  ASSERT_EQ(easy.size(), 4u);
  for (EpisodeRow& e : easy) e.metrics = easy.front().metrics;
  EXPECT_TRUE(BuildAggregates(easy).at(0).identical_across_seeds);
  easy.back().metrics["lin_vel_error_mps"] = metrics::MetricValue::Of(0.123456);
  EXPECT_FALSE(BuildAggregates(easy).at(0).identical_across_seeds);
  easy.back().metrics = easy.front().metrics;
  easy.back().status = EpisodeStatus::kError;
  EXPECT_FALSE(BuildAggregates(easy).at(0).identical_across_seeds);
  EXPECT_FALSE(BuildAggregates({easy.front()}).at(0).identical_across_seeds);
  // The sample results: difficulty 0's four seeds replay one walking record (the fixture has no noise source); the
  // harder cells fall at different times.
  EXPECT_TRUE(r.aggregates[0].identical_across_seeds);
  EXPECT_FALSE(r.aggregates[1].identical_across_seeds);
  EXPECT_FALSE(r.aggregates[2].identical_across_seeds);
  const std::string warning = IdenticalSeedsWarning(r.aggregates);
  EXPECT_EQ(warning.rfind("1 of 3 cells have episodes identical across their seeds", 0), 0u) << warning;
  EXPECT_NE(warning.find(": go1/builtin:trot/stairs@0/forward_then_turn"), std::string::npos) << warning;
  EXPECT_NE(SummaryMarkdown(r).find("- **warning**: 1 of 3 cells have episodes identical"), std::string::npos);
  r.aggregates[0].identical_across_seeds = false;
  EXPECT_EQ(IdenticalSeedsWarning(r.aggregates), "");
  EXPECT_EQ(SummaryMarkdown(r).find("**warning**"), std::string::npos);
}

TEST(Aggregation, ThresholdPerRobotPolicyTerrain) {
  const Results r = testing::MakeSweepResults();
  ASSERT_EQ(r.thresholds.size(), 1u);
  const ThresholdRow& t = r.thresholds[0];
  EXPECT_EQ(t.terrain_type, "stairs");
  EXPECT_EQ(t.threshold.status, metrics::ThresholdStatus::kCrossed);
  // 100 % at 0, 50 % at 0.5 (still at the level), 0 % at 1: falls through 50 % at 0.5.
  EXPECT_NEAR(*t.threshold.difficulty, 0.5, 1e-12);
  ASSERT_TRUE(t.threshold.lower.has_value());
  EXPECT_LT(*t.threshold.lower, 0.5);
}

TEST(Aggregation, NoThresholdForASingleDifficulty) {
  Results r = testing::MakeSweepResults();
  std::erase_if(r.episodes, [](const EpisodeRow& e) { return e.difficulty != 0.5; });
  FillAggregatesAndThresholds(&r);
  EXPECT_EQ(r.aggregates.size(), 1u);
  EXPECT_TRUE(r.thresholds.empty());
}

// A sweep's points carry what the difficulty means: the swept parameter (the one that changes) is found, and the
// threshold is given in it by linear interpolation. Stairs as the shipped map: step_height_m = 0.05 + 0.18 d, with a
// fixed step_width_m that is not swept.
TEST(Aggregation, ThresholdInTerrainUnits) {
  Results r = testing::MakeSweepResults();
  for (EpisodeRow& e : r.episodes) {
    e.terrain_params = {{"step_height_m", 0.05 + 0.18 * e.difficulty}, {"step_width_m", 0.31}};
  }
  FillAggregatesAndThresholds(&r);
  EXPECT_EQ(SweptParams(r.aggregates, "stairs"), std::vector<std::string>{"step_height_m"});
  EXPECT_EQ(r.aggregates[1].terrain_params,
            (TerrainParams{{"step_height_m", 0.05 + 0.18 * 0.5}, {"step_width_m", 0.31}}));
  ASSERT_EQ(r.thresholds.size(), 1u);
  const ThresholdRow& t = r.thresholds[0];
  ASSERT_EQ(t.params.size(), 1u);
  EXPECT_EQ(t.params[0].name, "step_height_m");
  // d* = 0.5 → 0.05 + 0.09 = 0.14 m; the interval ends map the same way.
  EXPECT_NEAR(*t.params[0].value, 0.14, 1e-12);
  EXPECT_NEAR(*t.params[0].lower, 0.05 + 0.18 * *t.threshold.lower, 1e-12);
  EXPECT_EQ(t.params[0].upper.has_value(), t.threshold.upper.has_value());
}

// A sweep's rows form their own curve along the parameter; its threshold is in the parameter's unit, and friction
// (harder when lower) is read from the high end down. The sweep's rows stay out of the difficulty curve's
// SweptParams.
TEST(Aggregation, ThresholdsAlongSweeps) {
  Results r = testing::MakeSweepResults();  // 100 % at d 0, 50 % at 0.5, 0 % at 1: d* = 0.5
  std::vector<EpisodeRow> grip = r.episodes;
  for (EpisodeRow& e : grip) {
    e.sweep = {"friction", 1.0 - e.difficulty};
    e.difficulty = 0.25;
  }
  std::vector<EpisodeRow> risers = r.episodes;
  for (EpisodeRow& e : risers) {
    e.sweep = {"step_height_m", 0.05 + 0.18 * e.difficulty};
    e.terrain_params = {{"step_height_m", e.sweep.value}};
    e.difficulty = 0.25;
  }
  r.episodes.insert(r.episodes.end(), grip.begin(), grip.end());
  r.episodes.insert(r.episodes.end(), risers.begin(), risers.end());
  FillAggregatesAndThresholds(&r);
  EXPECT_EQ(r.aggregates.size(), 9u);
  EXPECT_TRUE(SweptParams(r.aggregates, "stairs").empty());  // the difficulty rows have no parameters
  ASSERT_EQ(r.thresholds.size(), 3u);
  const ThresholdRow& difficulty = r.thresholds[0];
  const ThresholdRow& friction = r.thresholds[1];
  const ThresholdRow& riser = r.thresholds[2];
  EXPECT_EQ(difficulty.axis, "difficulty");
  EXPECT_NEAR(*difficulty.threshold.difficulty, 0.5, 1e-12);
  EXPECT_EQ(friction.axis, "friction");
  EXPECT_EQ(friction.at_difficulty, 0.25);
  EXPECT_NEAR(*friction.threshold.difficulty, 0.5, 1e-12);  // 1 − 0.5
  // The interval mirrored: its lower end is 1 − the difficulty curve's upper end.
  EXPECT_EQ(friction.threshold.lower.has_value(), difficulty.threshold.upper.has_value());
  if (difficulty.threshold.upper) {
    EXPECT_NEAR(*friction.threshold.lower, 1.0 - *difficulty.threshold.upper, 1e-12);
  }
  EXPECT_NEAR(*friction.threshold.upper, 1.0 - *difficulty.threshold.lower, 1e-12);
  ASSERT_EQ(friction.params.size(), 1u);
  EXPECT_EQ(friction.params[0].name, "friction");
  EXPECT_EQ(riser.axis, "step_height_m");
  EXPECT_NEAR(*riser.threshold.difficulty, 0.05 + 0.18 * 0.5, 1e-12);
  EXPECT_NEAR(*riser.threshold.lower, 0.05 + 0.18 * *difficulty.threshold.lower, 1e-12);
  EXPECT_NEAR(*riser.params[0].value, *riser.threshold.difficulty, 1e-12);
}

// An episode that walked off its tile counts in the metrics up to where it left, not in the success rate.
TEST(Aggregation, LeftTerrainIsNotScoredForSuccess) {
  Results r = testing::MakeSweepResults();
  std::erase_if(r.episodes, [](const EpisodeRow& e) { return e.difficulty != 0.0; });  // 4 successes
  r.episodes[0].status = EpisodeStatus::kLeftTerrain;
  r.episodes[0].metrics["success"] = metrics::MetricValue::Missing("left the terrain");
  FillAggregatesAndThresholds(&r);
  const AggregateRow& a = r.aggregates.at(0);
  EXPECT_EQ(a.status_counts.at("left_terrain"), 1);
  EXPECT_EQ(a.success_rate.n, 3);
  EXPECT_EQ(a.success_rate.successes, 3);
  EXPECT_EQ(a.metrics.at("lin_vel_error_mps").n + a.metrics.at("lin_vel_error_mps").n_missing, 4);
}

}  // namespace
}  // namespace locobench::reports
