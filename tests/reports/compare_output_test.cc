// The comparison's Markdown and JSON (reports/compare_markdown.h, reports/compare_json.h).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "paired_episodes.h"
#include "reports/compare_json.h"
#include "reports/compare_markdown.h"

namespace locobench::reports {
namespace {

using testing::MakeCell;

struct Sample {
  std::vector<EpisodeRow> a, b;
  std::vector<GateRule> rules;
  Comparison comparison;
  std::vector<GateCheck> checks;
};

// 10 seeds on flat: B fails six (a regression); B also lacks seed 9 of rough and has one error episode there.
Sample MakeSample() {
  Sample s;
  s.a = MakeCell(10, 0);
  s.b = MakeCell(10, 6);
  testing::Append(&s.a, MakeCell(10, 0, "builtin:trot", 0.0, "rough"));
  std::vector<EpisodeRow> rough = MakeCell(9, 0, "builtin:trot", 0.0, "rough");
  rough[0] = testing::MakeEpisode({.terrain = "rough", .seed = 0, .status = EpisodeStatus::kError});
  testing::Append(&s.b, rough);
  const metrics::MetricRegistry registry = metrics::MakeDefaultMetricRegistry();
  s.rules = {ParseGateRule("success_drop=0.1", registry)};
  s.comparison = CompareEpisodes({"base/results.json", &s.a, ""}, {"cand/results.json", &s.b, ""}, {"fell"});
  s.checks = EvaluateGate(s.comparison, s.rules);
  return s;
}

TEST(CompareOutput, MarkdownLeadsWithTheVerdictAndTheFailures) {
  const Sample s = MakeSample();
  const std::string md = ComparisonMarkdown(s.comparison, s.checks);
  EXPECT_NE(md.find("A (baseline): base/results.json, B (candidate): cand/results.json; 19 episode pairs in 2 "
                    "cells."),
            std::string::npos)
      << md;
  // no_errors fails on rough (one error episode), success_drop on flat.
  EXPECT_NE(md.find("**Verdict: regression** (2 of 4 checks failed)"), std::string::npos) << md;
  EXPECT_NE(md.find("| success_drop=0.1 | go1/builtin:trot/flat@0/forward | success 1.00 -> 0.400 over 10 pairs"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| no_errors | go1/builtin:trot/rough@0/forward | 0 error episodes in A, 1 in B"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| go1 | builtin:trot | flat | 0.0 | forward | 10 | 1.00 | 0.400 | 6 | 0 | 0.600 | 0.0313 | 0/0 |"),
            std::string::npos)
      << md;
  EXPECT_NE(
      md.find(
          "| go1 | builtin:trot | flat | 0.0 | forward | fell | 10 | 0.00 | 0.600 | 0.600 [0.231, 0.969] | worse |"),
      std::string::npos)
      << md;
  EXPECT_NE(md.find("- 1 episodes of A without a partner: go1/builtin:trot/rough@0/forward/seed9"), std::string::npos)
      << md;
}

TEST(CompareOutput, JsonCarriesVerdictChecksAndStatistics) {
  const Sample s = MakeSample();
  const nlohmann::json j = nlohmann::json::parse(ComparisonToJsonString(s.comparison, s.rules, s.checks));
  EXPECT_EQ(j.at("schema_version"), 1);
  EXPECT_EQ(j.at("verdict"), "regression");
  EXPECT_EQ(j.at("pairs"), 19);
  EXPECT_EQ(j.at("rules").at(0).at("kind"), "success_drop");
  EXPECT_DOUBLE_EQ(j.at("rules").at(0).at("magnitude").get<double>(), 0.1);
  EXPECT_TRUE(j.at("rules").at(0).at("metric").is_null());
  ASSERT_EQ(j.at("checks").size(), 4u);
  EXPECT_EQ(j.at("checks").at(0).at("rule"), "no_errors");
  EXPECT_EQ(j.at("checks").at(2).at("result"), "fail");
  const nlohmann::json& flat = j.at("cells").at(0);
  EXPECT_EQ(flat.at("terrain_type"), "flat");
  EXPECT_EQ(flat.at("success").at("a_only"), 6);
  EXPECT_DOUBLE_EQ(flat.at("success").at("p_value").get<double>(), 0.03125);
  EXPECT_EQ(flat.at("metrics").at(0).at("metric"), "fell");
  EXPECT_EQ(flat.at("metrics").at(0).at("verdict"), "worse");
  const nlohmann::json& rough = j.at("cells").at(1);
  EXPECT_EQ(rough.at("errors_b"), 1);
  EXPECT_EQ(rough.at("success").at("n"), 8);
  EXPECT_EQ(j.at("unpaired_a"), nlohmann::json::array({"go1/builtin:trot/rough@0/forward/seed9"}));
  EXPECT_TRUE(j.at("unpaired_b").empty());
  EXPECT_TRUE(j.at("thresholds").empty());
}

}  // namespace
}  // namespace locobench::reports
