// `locobench compare` as a nightly job uses it: exit codes (0 pass, 1 regression, 2 bad input), the JUnit and JSON
// files, two policies of one real run; and `locobench run` exiting 4 when episodes end in error.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../reports/paired_episodes.h"
#include "reports/aggregation.h"
#include "reports/results_json.h"
#include "results_text.h"
#include "shell.h"
#include "tests/temp_dir.h"

namespace locobench::bench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::Locobench;
using testing::ShellResult;

// A results directory holding these episodes.
std::string WriteResults(const fs::path& dir, std::vector<reports::EpisodeRow> episodes) {
  reports::Results results;
  results.context.locobench_version = "test";
  results.episodes = std::move(episodes);
  reports::FillAggregatesAndThresholds(&results);
  reports::WriteResultsJson(results, (dir / "results.json").string());
  return dir.string();
}

struct Fixture {
  fs::path dir;
  std::string base, same, regressed;
};

// base: 10 seeds all succeed; same: identical; regressed: seeds 0–5 fail (drop 0.6, McNemar p = 0.031).
Fixture MakeFixture(const std::string& label) {
  Fixture f;
  f.dir = locobench::testing::UniqueTempDir(label);
  f.base = WriteResults(f.dir / "base", reports::testing::MakeCell(10, 0));
  f.same = WriteResults(f.dir / "same", reports::testing::MakeCell(10, 0));
  f.regressed = WriteResults(f.dir / "regressed", reports::testing::MakeCell(10, 6));
  return f;
}

TEST(CompareCli, ExitZeroOnPassOneOnRegression) {
  const Fixture f = MakeFixture("compare-exit");
  // 10 pairs cannot show the default rule's 10-point success drop (McNemar needs 6 discordant pairs: 60 points):
  // the gate cannot tell, and says so, unless that is allowed.
  ShellResult r = Locobench("compare " + f.base + " " + f.same);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("**Verdict: cannot tell** (none failed, but 1 of 4 checks are underpowered"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("Underpowered:\n\n| rule | cell | measured |"), std::string::npos) << r.output;
  r = Locobench("compare " + f.base + " " + f.same + " --allow-underpowered");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("**Verdict: pass** (4 checks, none failed, 1 underpowered, allowed)"), std::string::npos)
      << r.output;
  r = Locobench("compare " + f.base + " " + f.regressed);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("**Verdict: regression**"), std::string::npos) << r.output;
  // The leaderboards side by side, after the verdict: flat success 10/10 → 4/10, below A's interval.
  EXPECT_LT(r.output.find("**Verdict"), r.output.find("## Leaderboard, A → B"));
  EXPECT_NE(r.output.find("success 10/10 = 100 % [72, 100] → 4/10 = 40 % [17, 69] ▼ · falls "), std::string::npos)
      << r.output;
  // The same drop against magnitudes on both sides of it.
  EXPECT_EQ(Locobench("compare " + f.base + " " + f.regressed + " --fail-on success_drop=0.5").exit_code, 1);
  EXPECT_EQ(Locobench("compare " + f.base + " " + f.regressed + " --fail-on success_drop=0.7").exit_code, 0);
  EXPECT_EQ(Locobench("compare " + f.base + " " + f.regressed + " --fail-on none").exit_code, 0);
}

TEST(CompareCli, WritesJunitAndJson) {
  const Fixture f = MakeFixture("compare-files");
  const std::string junit = (f.dir / "out" / "gate.xml").string(), json_path = (f.dir / "out" / "gate.json").string();
  const ShellResult r =
      Locobench("compare " + f.base + " " + f.regressed + " --junit " + junit + " --json " + json_path);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const ShellResult lint = testing::Shell("xmllint --noout --schema " + std::string(LOCOBENCH_SOURCE_DIR) +
                                          "/tests/fixtures/junit.xsd " + junit);
  EXPECT_EQ(lint.exit_code, 0) << lint.output;
  const std::string xml = testing::ReadText(junit);
  EXPECT_NE(xml.find("<testsuite name=\"success_drop=0.1\" tests=\"1\" failures=\"1\""), std::string::npos) << xml;
  const json j = json::parse(testing::ReadText(json_path));
  EXPECT_EQ(j.at("verdict"), "regression");
  EXPECT_EQ(j.at("rules").size(), 4u);  // the default set
  // --json -: JSON instead of Markdown on stdout.
  ShellResult out = Locobench("compare " + f.base + " " + f.same + " --json -");
  EXPECT_EQ(out.exit_code, 1);
  EXPECT_EQ(json::parse(out.output).at("verdict"), "underpowered");
  out = Locobench("compare " + f.base + " " + f.same + " --json - --allow-underpowered");
  EXPECT_EQ(out.exit_code, 0);
  const json passed = json::parse(out.output);
  EXPECT_EQ(passed.at("verdict"), "pass");
  for (const json& check : passed.at("checks")) {
    if (check.at("rule") == "success_drop=0.1") {
      EXPECT_EQ(check.at("detectable"), 0.6) << check;
    }
  }
}

TEST(CompareCli, BadInputExitsTwoNamingWhatIsWrong) {
  const Fixture f = MakeFixture("compare-bad");
  ShellResult r = Locobench("compare " + f.base + " " + (f.dir / "nothing").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("error: " + (f.dir / "nothing").string() + ": no such results file"), std::string::npos)
      << r.output;
  std::ofstream(f.dir / "broken.json") << "{\"episodes\": [";
  r = Locobench("compare " + f.base + " " + (f.dir / "broken.json").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("broken.json: episodes[0]: not valid JSON"), std::string::npos) << r.output;
  r = Locobench("compare " + f.base + " " + f.same + " --metric vel_error_xy");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("error: --metric: unknown metric 'vel_error_xy'; known: lin_vel_error_mps,"),
            std::string::npos)
      << r.output;
  r = Locobench("compare " + f.base + " " + f.same + " --fail-on success_drop=-1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("error: --fail-on: 'success_drop=-1': the magnitude must be a finite number >= 0"),
            std::string::npos)
      << r.output;
  r = Locobench("compare " + f.base + " " + f.same + " --fail-on falls=1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unknown rule 'falls'"), std::string::npos) << r.output;
  // No cells in common: the same robot and policy on another terrain.
  const std::string rough =
      WriteResults(f.dir / "rough", reports::testing::MakeCell(3, 0, "builtin:trot", 0.0, "rough"));
  r = Locobench("compare " + f.base + " " + rough);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("no episode pairs in common with " + f.base +
                          "/results.json (A has 10 episodes, B 3; "
                          "pairs need the same episode id)"),
            std::string::npos)
      << r.output;
  // A swept parameter no curve has: stairs sweeps step_height_m.
  std::vector<reports::EpisodeRow> sweep = reports::testing::MakeSweep({0, 0, 10});
  for (reports::EpisodeRow& e : sweep) e.terrain_params = {{"step_height_m", 0.05 + 0.18 * e.difficulty}};
  const std::string stairs = WriteResults(f.dir / "stairs", sweep);
  r = Locobench("compare " + stairs + " " + stairs + " --fail-on threshold_drop:step_heigth_m=0.01");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("error: --fail-on: 'threshold_drop:step_heigth_m=0.01': no compared threshold curve sweeps "
                          "step_heigth_m; swept: step_height_m"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(
      Locobench("compare " + stairs + " " + stairs + " --fail-on threshold_drop:step_height_m=0 --allow-underpowered")
          .exit_code,
      0);
  r = Locobench("compare " + f.base + " --policy builtin:trot");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--policy: give it twice"), std::string::npos) << r.output;
  r = Locobench("compare " + f.base + " --policy builtin:trot --policy go1-seed");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--policy: no episodes of policy 'go1-seed'; policies there: builtin:trot"),
            std::string::npos)
      << r.output;
}

TEST(CompareCli, ErrorEpisodesFailTheGate) {
  const fs::path dir = locobench::testing::UniqueTempDir("compare-errors");
  std::vector<reports::EpisodeRow> rows = reports::testing::MakeCell(3, 0);
  rows[1] = reports::testing::MakeEpisode({.seed = 1, .status = reports::EpisodeStatus::kError});
  const ShellResult r = Locobench("compare " + WriteResults(dir / "a", reports::testing::MakeCell(3, 0)) + " " +
                                  WriteResults(dir / "b", rows) + " --fail-on none");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("| no_errors | go1/builtin:trot/flat@0/forward | 0 error episodes in A, 1 in B"),
            std::string::npos)
      << r.output;
}

// A real run with two policies, compared inside its one results directory: builtin:stand does not walk the
// forward command builtin:trot follows, so its velocity error is higher on every seed (a regression), while the
// success drop over 3 seeds (3 discordant pairs, p = 0.25) cannot be significant: underpowered.
TEST(CompareCli, TwoPoliciesOfOneRealRun) {
  const fs::path dir = locobench::testing::UniqueTempDir("compare-policies");
  std::ofstream(dir / "two.json") << R"({"schema_version": 1, "name": "two", "robots": ["go1"],
    "policies": ["builtin:trot", "builtin:stand"], "terrains": [{"type": "flat"}],
    "commands": [{"name": "forward", "vx_mps": 0.5}], "seeds": [0, 1, 2], "episode_length_s": 3})";
  const ShellResult run =
      Locobench("run " + (dir / "two.json").string() + " --out " + (dir / "out").string() + " --jobs 2 --quiet");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string out = (dir / "out").string();
  ShellResult r = Locobench("compare " + out + " --policy builtin:trot --policy builtin:stand --json -");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const json j = json::parse(r.output);
  ASSERT_EQ(j.at("cells").size(), 1u);
  const json& cell = j.at("cells").at(0);
  EXPECT_EQ(cell.at("policy"), "builtin:trot vs builtin:stand");
  EXPECT_EQ(cell.at("pairs"), 3);
  bool velocity_failed = false;
  for (const json& check : j.at("checks")) {
    if (check.at("rule") == "metric_worse:lin_vel_error_mps=0.05") velocity_failed = check.at("result") == "fail";
    if (check.at("rule") == "success_drop=0.1") {
      EXPECT_EQ(check.at("result"), "underpowered") << check;  // at most 3 discordant pairs: p ≥ 0.25
      EXPECT_EQ(check.at("detectable"), "none") << check;
    }
  }
  EXPECT_TRUE(velocity_failed) << r.output;
  // A policy against itself: every paired difference is 0.
  r = Locobench("compare " + out + " --policy builtin:trot --policy builtin:trot --allow-underpowered");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

// A policy package whose ONNX file is not a model cannot run: its episodes end in error, and the run says so by its
// exit code (after writing its results).
TEST(RunCli, ErrorEpisodesExitFour) {
  const fs::path dir = locobench::testing::UniqueTempDir("run-errors");
  fs::create_directories(dir / "broken");
  fs::copy_file(std::string(LOCOBENCH_SOURCE_DIR) + "/policies/playground-go1/policy.json",
                dir / "broken" / "policy.json");
  std::ofstream(dir / "broken" / "go1_policy.onnx") << "not an ONNX model";
  std::ofstream(dir / "wrong.json") << R"({"schema_version": 1, "name": "wrong", "robots": ["go1"],
    "policies": ["builtin:stand", {"path": "broken"}], "terrains": [{"type": "flat"}],
    "commands": [{"name": "forward", "vx_mps": 0.5}], "seeds": [0], "episode_length_s": 1})";
  const ShellResult r =
      Locobench("run " + (dir / "wrong.json").string() + " --out " + (dir / "out").string() + " --quiet");
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("error: 1 of 2 episodes ended in error"), std::string::npos) << r.output;
  const json results = json::parse(testing::ReadText(dir / "out" / "results.json"));  // written all the same
  EXPECT_EQ(results.at("episodes").at(0).at("status"), "completed");
  EXPECT_EQ(results.at("episodes").at(1).at("status"), "error");
  // Without the broken policy the same suite exits 0.
  std::ofstream(dir / "fine.json") << R"({"schema_version": 1, "name": "fine", "robots": ["go1"],
    "policies": ["builtin:stand"], "terrains": [{"type": "flat"}],
    "commands": [{"name": "forward", "vx_mps": 0.5}], "seeds": [0], "episode_length_s": 1})";
  EXPECT_EQ(
      Locobench("run " + (dir / "fine.json").string() + " --out " + (dir / "fine").string() + " --quiet").exit_code, 0);
}

}  // namespace
}  // namespace locobench::bench
