#include "reports/compare.h"

#include <gtest/gtest.h>

#include "sample_results.h"

namespace locobench::reports {
namespace {

const MetricDelta* Find(const Comparison& c, double difficulty, const std::string& metric) {
  for (const MetricDelta& d : c.rows) {
    if (d.key.difficulty == difficulty && d.metric == metric) return &d;
  }
  return nullptr;
}

TEST(Compare, DeltasAndVerdicts) {
  const Results a = testing::MakeSweepResults();
  Results b = a;
  // B tracks velocity clearly worse at difficulty 0 (every episode +0.2 m/s error), and gains a cell.
  for (AggregateRow& row : b.aggregates) {
    if (row.key.difficulty != 0.0) continue;
    metrics::MetricSummary& s = row.metrics.at("lin_vel_error_mps");
    *s.mean += 0.2;
    *s.ci_low += 0.2;
    *s.ci_high += 0.2;
  }
  AggregateRow extra = b.aggregates[0];
  extra.key.terrain_type = "rough";
  b.aggregates.push_back(extra);

  const Comparison c = CompareResults(a, b, {"success_rate", "lin_vel_error_mps"});
  ASSERT_EQ(c.rows.size(), 6u);  // 3 shared cells × 2 metrics
  const MetricDelta* worse = Find(c, 0.0, "lin_vel_error_mps");
  ASSERT_NE(worse, nullptr);
  EXPECT_NEAR(*worse->delta, 0.2, 1e-12);
  EXPECT_EQ(worse->verdict, "worse");  // lower is better, and the intervals no longer overlap
  EXPECT_EQ(Find(c, 0.5, "lin_vel_error_mps")->verdict, "same");
  EXPECT_EQ(Find(c, 0.5, "success_rate")->verdict, "same");
  EXPECT_NEAR(*Find(c, 0.5, "success_rate")->delta, 0.0, 1e-12);
  ASSERT_EQ(c.only_in_b.size(), 1u);
  EXPECT_EQ(c.only_in_b[0].terrain_type, "rough");
  EXPECT_TRUE(c.only_in_a.empty());
  const std::string md = ComparisonMarkdown(c);
  EXPECT_NE(md.find("| lin_vel_error_mps |"), std::string::npos);
  EXPECT_NE(md.find("| worse |"), std::string::npos);
  EXPECT_NE(md.find("only in B: go1 | builtin:trot | rough"), std::string::npos);
}

}  // namespace
}  // namespace locobench::reports
