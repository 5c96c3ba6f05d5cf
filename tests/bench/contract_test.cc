// A policy package runs on its robot (issue 33): pairing it with another robot is refused before any episode runs,
// naming both robots and how to allow it; naming the robot on the entry runs it as a transfer test, recorded in
// results.json; builtin:trot on a robot without a tuning file warns and is recorded as untuned.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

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

}  // namespace
}  // namespace locobench::bench
