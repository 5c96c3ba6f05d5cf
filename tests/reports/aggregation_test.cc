#include "reports/aggregation.h"

#include <gtest/gtest.h>

#include "metrics/statistics.h"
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
