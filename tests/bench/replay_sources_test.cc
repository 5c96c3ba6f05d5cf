// report.html's robot and terrain sources from the suite results.json records (bench/replay_sources.h): the ground is
// the runner's own for each episode, whatever the policies are, and an unreadable suite is said so.
#include "bench/replay_sources.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "bench/results_directory.h"
#include "bench/runner.h"
#include "bench/suite.h"
#include "reports/results_dir.h"
#include "reports/results_json.h"
#include "small_suite.h"
#include "tests/temp_dir.h"

namespace locobench::bench {
namespace {

// A row with what picks an episode's ground and robot (the runner fills the rest).
reports::EpisodeRow RowOf(const Suite& suite, const EpisodeSpec& spec) {
  reports::EpisodeRow row;
  row.robot = suite.robot_labels[spec.robot];
  row.terrain_type = suite.terrains[spec.terrain].label;
  row.difficulty = spec.difficulty;
  row.command.name = suite.commands[spec.command].name;
  row.seed = spec.seed;
  return row;
}

TEST(ReplaySourcesTest, EachEpisodeGetsTheRunnersTerrainAndItsRobot) {
  nlohmann::json doc = testing::SmallSuite();
  const Suite suite = ParseSuite(doc, "small.json");
  reports::Results results;
  results.context.suite = suite.resolved;
  // A policy package next to a suite file that is not here: the report does not need it.
  results.context.suite["policies"].push_back({{"path", "no/such/package"}});
  const reports::ReplaySources sources = SuiteReplaySources(results, "/nonexistent");
  ASSERT_TRUE(sources.robot && sources.terrain) << sources.unavailable;
  EXPECT_EQ(sources.robot("go1")->name(), "go1");
  int rough = 0;
  for (const EpisodeSpec& spec : ExpandSuite(suite)) {
    const std::shared_ptr<const reports::HeightGrid> grid = sources.terrain(RowOf(suite, spec));
    const std::unique_ptr<terrains::Heightfield> expected = MakeEpisodeTerrain(suite, spec);
    ASSERT_EQ(grid != nullptr, expected != nullptr) << spec.id;
    if (!expected) continue;
    ++rough;
    const reports::HeightGrid want = ToHeightGrid(*expected);
    EXPECT_EQ(grid->nx, want.nx);
    EXPECT_EQ(grid->origin_W, want.origin_W);
    EXPECT_EQ(grid->heights_m, want.heights_m) << spec.id;
  }
  EXPECT_EQ(rough, 8);  // 2 policies × 2 difficulties × 2 seeds
  // Both policies' episodes on one ground share its grid.
  const std::vector<EpisodeSpec> specs = ExpandSuite(suite);
  const auto rough_of = [&](const std::string& policy) {
    for (const EpisodeSpec& spec : specs) {
      if (suite.policies[spec.policy].label == policy && spec.difficulty == 0.5 && spec.seed == 4) {
        return sources.terrain(RowOf(suite, spec));
      }
    }
    return std::shared_ptr<const reports::HeightGrid>();
  };
  EXPECT_NE(rough_of("builtin:stand"), nullptr);
  EXPECT_EQ(rough_of("builtin:stand"), rough_of("builtin:trot"));
}

TEST(ReplaySourcesTest, AnUnreadableSuiteLeavesTheSourcesEmptyAndSaysWhy) {
  reports::Results results;
  results.context.suite = {{"name", "old"}};
  const reports::ReplaySources sources = SuiteReplaySources(results, "dir");
  EXPECT_FALSE(sources.robot);
  EXPECT_NE(sources.unavailable.find("cannot be read back"), std::string::npos) << sources.unavailable;
  EXPECT_NE(sources.unavailable.find("dir/results.json: context.suite"), std::string::npos) << sources.unavailable;
}

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(ReplaySourcesTest, ReportDirRebuildsTheRunsReplaysFromResultsJson) {
  // `run` writes report.html from the live suite's results; `report DIR` from results.json alone. Same page.
  const std::filesystem::path dir = locobench::testing::UniqueTempDir("replay-sources");
  nlohmann::json doc = testing::SmallSuite();
  doc["policies"] = {"builtin:trot"};
  doc["terrains"] = {{{"type", "random_uniform"}, {"difficulty", 0.4}}};
  doc["seeds"] = {3};
  doc["episode_length_s"] = 1;
  const Suite suite = ParseSuite(doc, "suite.json");
  ResultsDirectory directory(dir.string(), suite, "", false);
  RunOptions options;
  options.on_record = [&](const EpisodeSpec& spec, reports::EpisodeRow* row, const metrics::EpisodeRecord& record,
                          const terrains::Heightfield* terrain) {
    directory.WriteEpisodeFiles(spec, row, record, terrain);
  };
  directory.Finish(RunEpisodes(suite, LoadSuiteResources(suite), ExpandSuite(suite), options), MakeContext(suite, 1));
  const std::string from_run = ReadFile(dir / "report.html");
  ASSERT_NE(from_run.find("id=\"replay-data\""), std::string::npos)
      << "no replay in the run's report (libjs-three installed?)";
  EXPECT_NE(from_run.find("\"terrain\":0"), std::string::npos);  // on the rough ground, not the plane

  reports::Results results = reports::ReadResultsJson((dir / "results.json").string());
  reports::WriteResultsDirectory(dir.string(), &results, SuiteReplaySources(results, dir.string()));
  EXPECT_EQ(ReadFile(dir / "report.html"), from_run);
}

}  // namespace
}  // namespace locobench::bench
