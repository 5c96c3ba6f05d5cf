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

}  // namespace
}  // namespace locobench::reports
