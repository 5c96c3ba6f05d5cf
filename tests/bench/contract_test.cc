// A policy package runs on its robot (issue 33): pairing it with another robot is refused before any episode runs,
// naming both robots and how to allow it; naming the robot on the entry runs it as a transfer test, recorded in
// results.json; builtin:trot on a robot without a tuning file warns and is recorded as untuned. A package's training
// gait is its episodes' unless the suite or its entry sets a field, and what lies outside its trained ranges warns.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "bench/suite.h"
#include "shell.h"
#include "tests/temp_dir.h"

namespace locobench::bench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::Locobench;

json Suite(const json& policies, const json& robots) {
  return {{"schema_version", 1},
          {"name", "contract"},
          {"robots", robots},
          {"policies", policies},
          {"terrains", {{{"type", "flat"}}}},
          {"commands", {{{"name", "fwd"}, {"vx_mps", 0.4}}}},
          {"seeds", {0}},
          {"episode_length_s", 1},
          {"initial", {{"joint_noise_rad", 0.03}}}};
}

json ReadJson(const fs::path& path) {
  std::ifstream in(path);
  return json::parse(in);
}

// Writes the suite into dir/NAME.json and runs it into dir/NAME.
testing::ShellResult RunSuite(const fs::path& dir, const std::string& name, const json& suite) {
  std::ofstream(dir / (name + ".json")) << suite.dump();
  return Locobench("run " + (dir / (name + ".json")).string() + " --quiet --out " + (dir / name).string());
}

TEST(PackageContract, APackageOnAnotherRobotIsRefusedUnlessNamedForIt) {
  const fs::path dir = locobench::testing::UniqueTempDir("contract");
  testing::ShellResult r = RunSuite(dir, "refused", Suite({"go1-seed"}, {"go1", "ask1"}));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("policies[0]: go1-seed was trained for go1, not ask1: a package runs on its own robot; to "
                          "run it on ask1 as a deliberate transfer test, give its entry \"robots\": [\"ask1\"]"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir / "refused" / "results.json"));  // no episode ran

  r = RunSuite(dir, "transfer", Suite({{{"name", "go1-seed"}, {"robots", {"go1", "ask1"}}}}, {"go1", "ask1"}));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json policy = ReadJson(dir / "transfer" / "results.json")["context"]["inputs"]["policies"][0];
  EXPECT_EQ(policy["trained_robot"], "go1");
  EXPECT_EQ(policy["transfer_to"], json({"ask1"}));
}

TEST(PackageContract, TheTrotOnARobotWithoutATuningFileIsUntuned) {
  const fs::path dir = locobench::testing::UniqueTempDir("contract-untuned");
  // Go1 under another name: no policies/builtin/params/<name>.json.
  fs::copy(fs::path(LOCOBENCH_SOURCE_DIR) / "robots/go1", dir / "dog", fs::copy_options::recursive);
  std::ifstream in(dir / "dog/robot.json");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text = std::regex_replace(text, std::regex("\"name\": \"go1\""), "\"name\": \"dog\"");
  std::ofstream(dir / "dog/robot.json") << text;
  const testing::ShellResult r =
      RunSuite(dir, "out", Suite({"builtin:trot"}, {(dir / "dog/robot.json").string(), "go1"}));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: builtin:trot on dog: no tuning file (policies/builtin/params/dog.json): it runs "
                          "on its default parameters, untuned for this robot"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("builtin:trot on go1: no tuning file"), std::string::npos) << r.output;
  const json builtin = ReadJson(dir / "out" / "results.json")["context"]["inputs"]["policies"][0]["builtin"];
  EXPECT_EQ(builtin["dog"].value("untuned", false), true) << builtin.dump();
  EXPECT_FALSE(builtin["go1"].contains("untuned")) << builtin.dump();
  EXPECT_TRUE(builtin["go1"].contains("tuning_file")) << builtin.dump();
}

json WithGait(json suite, const json& gait) {
  suite["gait"] = gait;
  return suite;
}

TEST(PackageContract, APackageRunsOnItsTrainingGaitUnlessTheSuiteOrEntrySetsAField) {
  const fs::path dir = locobench::testing::UniqueTempDir("contract-gait");
  const auto parse = [&](const json& suite) { return ParseSuite(suite, (dir / "suite.json").string()); };
  // No gait in the suite: ask1-seed's own (2.5 Hz, 0.10 m), not the 2 Hz / 0.08 m default; builtin:trot the default.
  bench::Suite s = parse(Suite({"builtin:trot", "ask1-seed"}, {"ask1"}));
  EXPECT_FALSE(s.policies[0].gait.has_value());
  EXPECT_EQ(s.gait.frequency_hz, 2.0);
  ASSERT_TRUE(s.policies[1].gait.has_value());
  EXPECT_EQ(s.policies[1].gait->frequency_hz, 2.5);
  EXPECT_EQ(s.policies[1].gait->swing_height_m, 0.1);
  EXPECT_TRUE(s.policies[1].outside_training.empty());
  EXPECT_EQ(s.resolved["policies"][1]["gait"]["frequency_hz"], 2.5);  // results.json's resolved suite has it
  // The suite sets the frequency: that field is the suite's, the swing still the package's.
  s = parse(WithGait(Suite({"ask1-seed"}, {"ask1"}), {{"frequency_hz", 3.0}}));
  EXPECT_EQ(s.policies[0].gait->frequency_hz, 3.0);
  EXPECT_EQ(s.policies[0].gait->swing_height_m, 0.1);
  // The entry sets the swing over both; ask1-seed was trained on 0.10 m and 2.5 Hz only, so both are flagged, and
  // so is a command past its trained speed.
  json suite = WithGait(Suite({{{"name", "ask1-seed"}, {"gait", {{"swing_height_m", 0.2}}}}}, {"ask1"}),
                        {{"frequency_hz", 3.0}});
  suite["commands"].push_back({{"name", "fast"}, {"vx_mps", 1.5}});
  s = parse(suite);
  EXPECT_EQ(s.policies[0].gait->frequency_hz, 3.0);
  EXPECT_EQ(s.policies[0].gait->swing_height_m, 0.2);
  EXPECT_EQ(s.policies[0].outside_training,
            (std::vector<std::string>{"gait: frequency_hz 3 outside the trained [2.5, 2.5]",
                                      "gait: swing_height_m 0.2 outside the trained [0.1, 0.1]",
                                      "command fast: vx_mps 1.5 outside the trained [-0.4, 1]"}));
}

TEST(PackageContract, ResultsRecordTheEffectiveGaitAndWhatLayOutsideTraining) {
  const fs::path dir = locobench::testing::UniqueTempDir("contract-record");
  json suite = Suite({"builtin:trot", "ask1-seed"}, {"ask1"});
  suite["commands"].push_back({{"name", "fast"}, {"vx_mps", 1.5}});
  const testing::ShellResult r = RunSuite(dir, "run", suite);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: ask1-seed: command fast: vx_mps 1.5 outside the trained [-0.4, 1] (policy.json "
                          "training.command_ranges)"),
            std::string::npos)
      << r.output;
  const json results = ReadJson(dir / "run" / "results.json");
  const json& trot = results["context"]["inputs"]["policies"][0];
  const json& seed = results["context"]["inputs"]["policies"][1];
  EXPECT_EQ(trot["gait"]["frequency_hz"], 2.0);  // the suite's (default) gait
  EXPECT_EQ(seed["gait"]["frequency_hz"], 2.5);  // the package's
  EXPECT_EQ(seed["gait"]["swing_height_m"], 0.1);
  EXPECT_EQ(seed["training"]["command_ranges"]["vx_mps"], json({-0.4, 1.0}));
  EXPECT_EQ(seed["outside_training"], json({"command fast: vx_mps 1.5 outside the trained [-0.4, 1]"}));
  // summary.md names each policy's gait, and what lay outside its training.
  std::ifstream in(dir / "run" / "summary.md");
  const std::string summary((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(summary.find("- gait: builtin:trot 2 Hz, stance 0.5, swing 0.08 m; ask1-seed 2.5 Hz, stance 0.5, swing "
                         "0.1 m\n"),
            std::string::npos)
      << summary;
  EXPECT_NE(summary.find("- **outside training**: ask1-seed: command fast: vx_mps 1.5 outside the trained [-0.4, 1]"),
            std::string::npos)
      << summary;
}

}  // namespace
}  // namespace locobench::bench
