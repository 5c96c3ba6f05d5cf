// suites/nightly.json as issue 35 asks for it: every shipped policy on its robot, every terrain type swept in
// difficulty, pushes as a variant, and enough seeds that the gate catches a 20-point drop in success on every cell
// (tested by editing the suite's own episodes, without running them).
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "bench/runner.h"
#include "bench/suite.h"
#include "common/input_file.h"
#include "metrics/metric_registry.h"
#include "reports/compare.h"
#include "reports/gate_rules.h"
#include "terrains/terrain_registry.h"

namespace locobench::bench {
namespace {

namespace fs = std::filesystem;

const Suite& Nightly() {
  static const Suite suite = LoadSuite(std::string(LOCOBENCH_SOURCE_DIR) + "/suites/nightly.json");
  return suite;
}

TEST(NightlySuite, RunsEveryTrainedPackageOnItsRobotAndBothTrots) {
  const Suite& suite = Nightly();
  std::map<std::string, std::vector<std::string>> robots_of;  // policy name → robots it runs on
  std::set<std::string> labels;
  for (const PolicyRef& p : suite.policies) {
    labels.insert(p.label);
    robots_of[p.name] = p.robots.empty() ? suite.robots : p.robots;
  }
  int packages = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(LOCOBENCH_SOURCE_DIR) / "policies")) {
    const fs::path file = entry.path() / "policy.json";
    if (!fs::exists(file)) continue;
    const nlohmann::json package = nlohmann::json::parse(ReadInputFile(file.string(), "policy.json"));
    const nlohmann::json samples = package.at("provenance").value("samples", nlohmann::json());
    const std::string name = entry.path().filename().string();
    if (samples.is_number() && samples.get<double>() == 0.0) {  // untrained (ask1-seed-init): nothing to benchmark
      EXPECT_FALSE(robots_of.count(name)) << name;
      continue;
    }
    ++packages;
    ASSERT_TRUE(robots_of.count(name)) << name << " is shipped but not in the nightly";
    EXPECT_EQ(robots_of[name], std::vector<std::string>{package.at("robot").get<std::string>()}) << name;
  }
  EXPECT_GE(packages, 11);
  EXPECT_TRUE(labels.count("builtin:trot"));
  EXPECT_TRUE(labels.count("builtin:trot_perceptive"));
  EXPECT_EQ(robots_of["builtin:trot"], (std::vector<std::string>{"go1", "ask1"}));
}

TEST(NightlySuite, SweepsEveryTerrainTypeAndPushesAsAVariant) {
  const Suite& suite = Nightly();
  std::set<std::string> types;
  for (const TerrainEntry& t : suite.terrains) {
    types.insert(t.spec.type);
    if (t.spec.type != "flat") EXPECT_GE(t.difficulties.size(), 3u) << t.label;
  }
  for (const std::string& type : terrains::TerrainTypeNames()) EXPECT_TRUE(types.count(type)) << type;
  ASSERT_EQ(suite.sweeps.size(), 1u);
  EXPECT_EQ(suite.sweeps[0].parameter, "push_velocity_mps");
  EXPECT_EQ(suite.sweeps[0].values, (std::vector<double>{0.0, 0.5}));
  EXPECT_EQ(suite.seeds.size(), 30u);
}

// The nightly's episodes as rows without running them: every one a success but seeds below `failing_seeds`.
std::vector<reports::EpisodeRow> Rows(const Suite& suite, const std::vector<EpisodeSpec>& specs, int failing_seeds) {
  std::vector<reports::EpisodeRow> rows;
  rows.reserve(specs.size());
  for (const EpisodeSpec& spec : specs) {
    reports::EpisodeRow row = EpisodeIdentity(suite, spec);
    const bool failed = row.seed < static_cast<std::uint64_t>(failing_seeds);
    row.status = failed ? reports::EpisodeStatus::kFell : reports::EpisodeStatus::kCompleted;
    row.metrics["success"] = metrics::MetricValue::Of(failed ? 0.0 : 1.0);
    rows.push_back(std::move(row));
  }
  return rows;
}

TEST(NightlySuite, TheGateCatchesATwentyPointDropInSuccessOnEveryCell) {
  const Suite& suite = Nightly();
  const std::vector<EpisodeSpec> specs = ExpandSuite(suite);
  const std::vector<reports::EpisodeRow> base = Rows(suite, specs, 0);
  const std::vector<reports::EpisodeRow> dropped = Rows(suite, specs, 6);  // 6 of 30 seeds: 20 points
  const reports::Comparison c = reports::CompareEpisodes({"base", &base, ""}, {"dropped", &dropped, ""}, {});
  const metrics::MetricRegistry registry = metrics::MakeDefaultMetricRegistry();
  const std::vector<reports::GateCheck> checks =
      reports::EvaluateGate(c, {reports::ParseGateRule("success_drop=0.2", registry)});
  int success_checks = 0;
  for (const reports::GateCheck& check : checks) {
    if (check.kind != reports::RuleKind::kSuccessDrop) continue;
    ++success_checks;
    EXPECT_EQ(check.result, reports::CheckResult::kFail) << check.subject << ": " << check.message;
    ASSERT_TRUE(check.detectable);
    EXPECT_LE(*check.detectable, 0.2 + 1e-12) << check.subject;
  }
  EXPECT_EQ(static_cast<size_t>(success_checks), c.cells.size());
  EXPECT_EQ(c.cells.size() * 30, specs.size());  // every cell has its 30 seeds
  // The same gate between two identical nights passes every cell, and is not underpowered.
  const reports::Comparison same = reports::CompareEpisodes({"base", &base, ""}, {"again", &base, ""}, {});
  EXPECT_TRUE(reports::GatePassed(reports::EvaluateGate(same, {reports::ParseGateRule("success_drop=0.2", registry)})));
  // With the old nightly's 5 seeds a 20-point drop is 1 discordant pair, which McNemar's test cannot call: every
  // check is underpowered.
  std::vector<reports::EpisodeRow> five_base, five_dropped;
  for (size_t i = 0; i < base.size(); ++i) {
    if (base[i].seed < 5) {
      five_base.push_back(base[i]);
      five_dropped.push_back(base[i]);
      if (base[i].seed == 0) {
        five_dropped.back().status = reports::EpisodeStatus::kFell;
        five_dropped.back().metrics["success"] = metrics::MetricValue::Of(0.0);
      }
    }
  }
  const reports::Comparison five = reports::CompareEpisodes({"5", &five_base, ""}, {"5d", &five_dropped, ""}, {});
  for (const reports::GateCheck& check :
       reports::EvaluateGate(five, {reports::ParseGateRule("success_drop=0.2", registry)})) {
    if (check.kind == reports::RuleKind::kSuccessDrop) {
      EXPECT_EQ(check.result, reports::CheckResult::kUnderpowered) << check.subject;
    }
  }
}

}  // namespace
}  // namespace locobench::bench
