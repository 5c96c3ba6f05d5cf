#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"
#include "metrics/aggregate.h"
#include "metrics/statistics.h"
#include "metrics/threshold.h"

namespace locobench::metrics {
namespace {

TEST(Statistics, MeanStdMedian) {
  const std::vector<double> x{2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0};
  EXPECT_DOUBLE_EQ(Mean(x), 5.0);
  EXPECT_NEAR(SampleStd(x), std::sqrt(32.0 / 7.0), 1e-12);
  EXPECT_DOUBLE_EQ(Median(x), 4.5);
  EXPECT_DOUBLE_EQ(Median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_THROW(Mean({}), InternalError);
}

TEST(Statistics, StudentTQuantiles) {
  EXPECT_NEAR(StudentT975(1), 12.7062, 1e-4);
  EXPECT_NEAR(StudentT975(9), 2.2622, 1e-4);
  EXPECT_NEAR(StudentT975(30), 2.0423, 1e-4);
  EXPECT_NEAR(StudentT975(40), 2.0211, 1e-4);   // tables: 2.0211
  EXPECT_NEAR(StudentT975(120), 1.9799, 1e-4);  // tables: 1.9799
  EXPECT_NEAR(StudentT975(100000), kZ975, 1e-4);
}

TEST(Statistics, TIntervalForTheMean) {
  // Five values 1..5: mean 3, s = sqrt(2.5), t(0.975, 4) = 2.7764.
  const Interval ci = MeanInterval95({1.0, 2.0, 3.0, 4.0, 5.0});
  const double half = 2.7764 * std::sqrt(2.5) / std::sqrt(5.0);
  EXPECT_NEAR(ci.lower, 3.0 - half, 1e-9);
  EXPECT_NEAR(ci.upper, 3.0 + half, 1e-9);
}

TEST(Statistics, WilsonInterval) {
  // 8 of 10: Wilson 95 % = [0.4902, 0.9433] (Newcombe 1998, Table I style values).
  const Interval w = WilsonInterval(8, 10);
  EXPECT_NEAR(w.lower, 0.4902, 1e-4);
  EXPECT_NEAR(w.upper, 0.9433, 1e-4);
  // 0 of 10: lower bound exactly 0, upper 0.2775.
  const Interval z = WilsonInterval(0, 10);
  EXPECT_DOUBLE_EQ(z.lower, 0.0);
  EXPECT_NEAR(z.upper, 0.2775, 1e-4);
  const Interval a = WilsonInterval(10, 10);
  EXPECT_DOUBLE_EQ(a.upper, 1.0);
}

TEST(Statistics, McNemarExact) {
  // By hand: 6 discordant pairs all one way: 2 · (1/2)^6 = 0.03125; five: 2 · (1/2)^5 = 0.0625.
  EXPECT_DOUBLE_EQ(McNemarExactPValue(6, 0), 0.03125);
  EXPECT_DOUBLE_EQ(McNemarExactPValue(0, 5), 0.0625);
  // 7 against 2: 2 · (C(9,0) + C(9,1) + C(9,2)) / 2^9 = 2 · 46/512.
  EXPECT_NEAR(McNemarExactPValue(7, 2), 0.1796875, 1e-12);
  EXPECT_DOUBLE_EQ(McNemarExactPValue(1, 1), 1.0);  // 2 · 3/4 capped at 1
  EXPECT_DOUBLE_EQ(McNemarExactPValue(0, 0), 1.0);
  // Beyond where 2^n underflows a double; exact value from Python's fractions (sum of comb(1100, k), k ≤ 500).
  EXPECT_NEAR(McNemarExactPValue(600, 500), 0.0028195449914364275, 1e-12);
}

TEST(Aggregate, BoundedMetricIntervalIsClampedToItsRange) {
  // Three velocity errors, one far off: mean 0.21, t-interval 0.21 ± 4.3027 · s/√3 = [−0.6291, 1.0491] (by hand,
  // s = stdev(0.01, 0.02, 0.60)); an error is ≥ 0, so the interval starts at 0.
  const std::vector<MetricValue> v{MetricValue::Of(0.01), MetricValue::Of(0.02), MetricValue::Of(0.60)};
  const MetricSummary unbounded = SummarizeMetric(v);
  EXPECT_NEAR(*unbounded.ci_low, -0.6291, 1e-4);
  const MetricSummary clamped = SummarizeMetric(v, kNonNegative);
  EXPECT_DOUBLE_EQ(*clamped.ci_low, 0.0);
  EXPECT_NEAR(*clamped.ci_high, 1.0491, 1e-4);
  // The same values as fractions: the upper end stops at 1.
  EXPECT_DOUBLE_EQ(*SummarizeMetric(v, kFraction).ci_high, 1.0);
  // SummarizeMetricMaps takes each metric's range from the registry: lin_vel_error_mps is ≥ 0, joint_limit_margin_rad
  // is unbounded (negative when a limit was passed).
  MetricMap a{{"lin_vel_error_mps", MetricValue::Of(0.01)}, {"joint_limit_margin_rad", MetricValue::Of(0.01)}};
  MetricMap b{{"lin_vel_error_mps", MetricValue::Of(0.02)}, {"joint_limit_margin_rad", MetricValue::Of(0.02)}};
  MetricMap c{{"lin_vel_error_mps", MetricValue::Of(0.60)}, {"joint_limit_margin_rad", MetricValue::Of(0.60)}};
  const auto maps = SummarizeMetricMaps({&a, &b, &c});
  EXPECT_DOUBLE_EQ(*maps.at("lin_vel_error_mps").ci_low, 0.0);
  EXPECT_NEAR(*maps.at("joint_limit_margin_rad").ci_low, -0.6291, 1e-4);
}

TEST(Aggregate, MissingValuesAreCountedNotAveraged) {
  const std::vector<MetricValue> v{MetricValue::Of(3.2), MetricValue::Missing("no fall"), MetricValue::Of(4.8),
                                   MetricValue::Missing("no fall")};
  const MetricSummary s = SummarizeMetric(v);
  EXPECT_EQ(s.n, 2);
  EXPECT_EQ(s.n_missing, 2);
  EXPECT_DOUBLE_EQ(*s.mean, 4.0);
  EXPECT_DOUBLE_EQ(*s.median, 4.0);
  EXPECT_NEAR(*s.std, std::sqrt(1.28), 1e-12);
  EXPECT_NEAR(*s.ci_low, 4.0 - 12.7062 * std::sqrt(1.28) / std::sqrt(2.0), 1e-9);

  const MetricSummary one = SummarizeMetric({MetricValue::Of(1.0)});
  EXPECT_EQ(one.n, 1);
  EXPECT_FALSE(one.std.has_value());
  EXPECT_FALSE(one.ci_low.has_value());
}

TEST(Aggregate, MetricMapsAndSuccessRate) {
  const MetricMap a{{"x", MetricValue::Of(1.0)}, {"y", MetricValue::Of(2.0)}};
  const MetricMap b{{"x", MetricValue::Of(3.0)}};
  const auto s = SummarizeMetricMaps({&a, &b});
  EXPECT_DOUBLE_EQ(*s.at("x").mean, 2.0);
  EXPECT_EQ(s.at("y").n, 1);
  EXPECT_EQ(s.at("y").n_missing, 1);
  const SuccessRate r = MakeSuccessRate(8, 10);
  EXPECT_DOUBLE_EQ(*r.rate, 0.8);
  EXPECT_NEAR(*r.lower, 0.4902, 1e-4);
  EXPECT_FALSE(MakeSuccessRate(0, 0).rate.has_value());
}

TEST(Threshold, InterpolatedCrossing) {
  // Success 10/10, 8/10, 2/10, 0/10 at difficulties 0, 0.25, 0.5, 0.75: crosses 0.5 halfway between 0.25 and 0.5.
  const Threshold t = SuccessThreshold({{0.5, 2, 10}, {0.0, 10, 10}, {0.75, 0, 10}, {0.25, 8, 10}});
  EXPECT_EQ(t.status, ThresholdStatus::kCrossed);
  ASSERT_TRUE(t.difficulty.has_value());
  EXPECT_NEAR(*t.difficulty, 0.375, 1e-12);
  // The interval brackets the estimate: the Wilson lower curve falls first, the upper curve last.
  ASSERT_TRUE(t.lower.has_value());
  ASSERT_TRUE(t.upper.has_value());
  EXPECT_LT(*t.lower, *t.difficulty);
  EXPECT_GT(*t.upper, *t.difficulty);
  // Lower curve: 0.7225 at 0 (Wilson of 10/10), 0.4902 at 0.25 → crosses between 0 and 0.25.
  const Interval w10 = WilsonInterval(10, 10), w8 = WilsonInterval(8, 10);
  EXPECT_NEAR(*t.lower, 0.25 * (w10.lower - 0.5) / (w10.lower - w8.lower), 1e-12);
}

TEST(Threshold, OutOfRangeCases) {
  EXPECT_EQ(SuccessThreshold({{0.0, 10, 10}, {1.0, 9, 10}}).status, ThresholdStatus::kAboveRange);
  EXPECT_FALSE(SuccessThreshold({{0.0, 10, 10}, {1.0, 9, 10}}).difficulty.has_value());
  EXPECT_EQ(SuccessThreshold({{0.0, 1, 10}, {1.0, 0, 10}}).status, ThresholdStatus::kBelowRange);
  EXPECT_EQ(SuccessThreshold({}).status, ThresholdStatus::kNoData);
  EXPECT_EQ(ToString(ThresholdStatus::kAboveRange), "above_range");
  // Exactly at the level, then below: the crossing is at the point that still meets the level.
  EXPECT_NEAR(*FirstFallThrough({0.0, 0.5, 1.0}, {1.0, 0.5, 0.0}, 0.5), 0.5, 1e-12);
}

}  // namespace
}  // namespace locobench::metrics
