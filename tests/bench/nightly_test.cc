// scripts/nightly.sh as a nightly job runs it (docs/nightly.md): the first night becomes the baseline, a night that
// passes the gate replaces it, a night that regresses fails with the baseline kept, and each night is published.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "shell.h"
#include "tests/temp_dir.h"

namespace locobench::bench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string ReadText(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void WriteSuite(const fs::path& path, double vx_mps) {
  const json suite = {{"schema_version", 1},
                      {"name", "tiny_nightly"},
                      {"robots", {"go1"}},
                      {"policies", {"builtin:trot"}},
                      {"terrains", {{{"type", "flat"}}}},
                      {"commands", {{{"name", "fwd"}, {"vx_mps", vx_mps}}}},
                      {"seeds", {{"first", 0}, {"count", 3}}},
                      {"episode_length_s", 2},
                      {"initial", {{"joint_noise_rad", 0.03}}},
                      {"traces", "first_seed"}};
  std::ofstream(path) << suite.dump(2);
}

testing::ShellResult Night(const fs::path& dir, const std::string& suite) {
  // Nights are named by the second they start.
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  return testing::Shell("LOCOBENCH=" + std::string(LOCOBENCH_CLI) + " " + std::string(LOCOBENCH_SOURCE_DIR) +
                        "/scripts/nightly.sh --state " + (dir / "state").string() + " --suite " + suite +
                        " --publish " + (dir / "www").string() +
                        " --jobs 2 -- --fail-on metric_worse:lin_vel_error_mps=0.05");
}

TEST(NightlyScript, FirstNightIsTheBaselineAPassReplacesItARegressionKeepsIt) {
  const fs::path dir = locobench::testing::UniqueTempDir("nightly");
  const std::string suite = (dir / "suite.json").string();
  WriteSuite(suite, 0.5);

  testing::ShellResult r = Night(dir, suite);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("no baseline yet: this run is the baseline"), std::string::npos) << r.output;
  ASSERT_TRUE(fs::is_regular_file(dir / "state/baseline/results.json"));
  EXPECT_TRUE(fs::is_regular_file(dir / "www/latest/report.html"));
  const std::string first = ReadText(dir / "state/baseline/ACCEPTED_FROM");

  // The same suite again: every paired difference is 0, the gate passes and the night is the new baseline.
  r = Night(dir, suite);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string second = ReadText(dir / "state/baseline/ACCEPTED_FROM");
  EXPECT_NE(second, first);
  const fs::path second_night = second.substr(0, second.find('\n'));
  EXPECT_NE(ReadText(second_night / "compare.md").find("**Verdict: pass**"), std::string::npos);
  EXPECT_EQ(json::parse(ReadText(second_night / "compare.json")).at("verdict"), "pass");
  EXPECT_TRUE(fs::is_regular_file(second_night / "compare.xml"));

  // The command under the same name asks for 1.5 m/s, which the trot does not follow: the velocity error grows on
  // every seed, the gate fails, and the baseline stays the second night.
  WriteSuite(suite, 1.5);
  r = Night(dir, suite);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("the gate failed, exit 1"), std::string::npos) << r.output;
  EXPECT_EQ(ReadText(dir / "state/baseline/ACCEPTED_FROM"), second);
  int nights = 0;
  for (const auto& entry : fs::directory_iterator(dir / "state/runs")) nights += entry.is_directory();
  EXPECT_EQ(nights, 3);  // the failed night is kept
  // Published all the same: the report of the night that failed is the one to look at.
  EXPECT_NE(ReadText(dir / "www/latest/results.json").find("\"vx_mps\": 1.5"), std::string::npos);

  // A night whose results came from elsewhere (a Slurm merge): the baseline itself, copied, passes and moves in.
  fs::copy(dir / "state/baseline", dir / "merged", fs::copy_options::recursive);
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  r = testing::Shell("LOCOBENCH=" + std::string(LOCOBENCH_CLI) + " " + std::string(LOCOBENCH_SOURCE_DIR) +
                     "/scripts/nightly.sh --state " + (dir / "state").string() + " --results " +
                     (dir / "merged").string() + " -- --fail-on metric_worse:lin_vel_error_mps=0.05");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(dir / "merged"));
  EXPECT_NE(ReadText(dir / "state/baseline/ACCEPTED_FROM"), second);

  // Bad input: no state directory.
  r = testing::Shell(std::string(LOCOBENCH_SOURCE_DIR) + "/scripts/nightly.sh --suite " + suite);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--state DIR is required"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace locobench::bench
