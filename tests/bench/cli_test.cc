// The locobench command line as a user meets it: exit codes, error text on stderr, help.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "shell.h"
#include "tests/temp_dir.h"

namespace {

using Result = locobench::bench::testing::ShellResult;
using locobench::bench::testing::Locobench;

TEST(CliTest, HelpListsTheCommands) {
  const Result r = Locobench("--help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* command : {"run", "robot", "terrain", "policy", "merge", "slurm"}) {
    EXPECT_NE(r.output.find(command), std::string::npos) << command;
  }
}

TEST(CliTest, UnknownRobotExitsTwoWithItsName) {
  const Result r = Locobench("robot inspect no_such_robot");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("no_such_robot: no such robot"), std::string::npos) << r.output;
}

TEST(CliTest, RobotInspectJsonHasTheModel) {
  const Result r = Locobench("robot inspect go1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("\"total_mass_kg\""), std::string::npos);
  EXPECT_NE(r.output.find("FR_calf_joint"), std::string::npos);
}

TEST(CliTest, RobotStandReportsAndSucceeds) {
  const Result r = Locobench("robot stand ask1 --seconds 3");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("verdict: stood"), std::string::npos) << r.output;
}

TEST(CliTest, TerrainCommandPrintsStairStatistics) {
  const Result r = Locobench("terrain --type pyramid_stairs_up --difficulty 0.5 --seed 1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("step_height_m"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("0.14"), std::string::npos) << r.output;
}

TEST(CliTest, TerrainCommandNamesItsGround) {
  Result r = Locobench("terrain --type stairs_straight --seed 1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("ground exact: 17 x 1 flat cells"), std::string::npos) << r.output;
  r = Locobench("terrain --type stairs_straight --seed 1 --ground heightfield");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("ground heightfield"), std::string::npos) << r.output;
  r = Locobench("terrain --type waves --seed 1 --ground exact");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--ground: terrain type 'waves' has no exact geometry"), std::string::npos) << r.output;
}

TEST(CliTest, BadTerrainArgumentsExitTwoNamingTheParameter) {
  Result r = Locobench("terrain --type stairz --difficulty 0.5 --seed 1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("stairz"), std::string::npos) << r.output;
  r = Locobench("terrain --type flat --difficulty 1.5 --seed 1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("difficulty"), std::string::npos) << r.output;
}

// --version names the commit the binary was built from, as results.json's context does (bench/build_info.h).
TEST(CliTest, VersionNamesTheBuild) {
  const Result r = Locobench("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.output.rfind("locobench ", 0), 0u) << r.output;
  EXPECT_NE(r.output.find("(commit "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(" build, Bullet "), std::string::npos) << r.output;
}

TEST(CliTest, BadSuiteExitsTwoNamingTheField) {
  const auto dir = locobench::testing::UniqueTempDir("cli-bad-suite");
  const auto path = dir / "bad_suite.json";
  std::ofstream(path) << R"({"robots": ["go1"], "policies": ["builtin:trot"], "terrains": [{"type": "flat",
    "difficulties": [0.5, 2]}], "commands": [{"name": "f", "vx_mps": 0.5}], "seeds": [0]})";
  const Result r = Locobench("run " + path.string() + " --out " + (dir / "never").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("terrains[0].difficulties[1]: must be in [0, 1], got 2"), std::string::npos) << r.output;
}

TEST(CliTest, BadShardsExitTwoNamingTheFlag) {
  const auto dir = locobench::testing::UniqueTempDir("cli-bad-shard");
  const std::string smoke = std::string(LOCOBENCH_SOURCE_DIR) + "/suites/smoke.json";
  Result r = Locobench("run " + smoke + " --shard 4/3 --out " + (dir / "never").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("error: --shard: must be I/N with 1 <= I <= N (shard I of N), got '4/3'"), std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "never"));
  r = Locobench("slurm " + smoke + " --shards 19 --out " + (dir / "never").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("error: --shards: 19 shards for 18 episodes: some would be empty"), std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "never"));
}

TEST(CliTest, SlurmWritesBothScriptsAndHowToSubmitThem) {
  const auto dir = locobench::testing::UniqueTempDir("cli-slurm");
  const Result r = Locobench(std::string("slurm ") + LOCOBENCH_SOURCE_DIR + "/suites/smoke.json --shards 3 --out " +
                             (dir / "out").string() + " --partition cpu --time 10");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string array = (dir / "out" / "slurm" / "shards.sbatch").string();
  const std::string merge = (dir / "out" / "slurm" / "merge.sbatch").string();
  EXPECT_NE(r.output.find("array=$(sbatch --parsable '" + array + "')"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("sbatch --dependency=afterok:$array '" + merge + "'"), std::string::npos) << r.output;
  std::ifstream in(array);
  const std::string script((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(script.find("#SBATCH --partition=cpu\n#SBATCH --time=10\n"), std::string::npos) << script;
  EXPECT_NE(script.find("/suites/smoke.json' --shard \"${SLURM_ARRAY_TASK_ID}/3\""), std::string::npos) << script;
  EXPECT_TRUE(std::filesystem::exists(merge));
}

TEST(CliTest, PolicyInspectShowsTheTensors) {
  const Result r = Locobench(std::string("policy inspect ") + LOCOBENCH_SOURCE_DIR + "/policies/playground-go1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("continuous_actions"), std::string::npos) << r.output;
}

}  // namespace
