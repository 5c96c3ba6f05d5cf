// results.json's context.inputs: the files a run read, with digests a user can check with sha256sum.
#include "bench/provenance.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <string>

#include "common/sha256.h"
#include "policies/builtin/builtin_policy.h"
#include "small_suite.h"

namespace locobench::bench {
namespace {

// sha256sum's digest of a file: an implementation other than ours.
std::string Sha256Sum(const std::string& path) {
  FILE* pipe = popen(("sha256sum '" + path + "'").c_str(), "r");
  std::array<char, 65> digest{};
  const size_t n = fread(digest.data(), 1, 64, pipe);
  pclose(pipe);
  return std::string(digest.data(), n);
}

TEST(ProvenanceTest, RecordsEveryInputFileWithItsDigestAndTheTuningUsed) {
  nlohmann::json doc = testing::SmallSuite();
  doc["policies"][1] = {{"name", "builtin:trot"}, {"params", {{"swing_height_m", 0.09}}}};
  const Suite suite = ParseSuite(doc, std::string(LOCOBENCH_SOURCE_DIR) + "/suites/smoke.json");
  const nlohmann::json inputs = SuiteInputs(suite, LoadSuiteResources(suite));

  EXPECT_EQ(inputs["suite"]["sha256"], Sha256Sum(suite.file));
  const nlohmann::json& robot = inputs["robots"][0];
  EXPECT_EQ(robot["name"], "go1");
  EXPECT_EQ(robot["urdf"]["sha256"], Sha256Sum(robot["urdf"]["path"]));
  EXPECT_EQ(robot["robot_json"]["sha256"], Sha256Sum(robot["robot_json"]["path"]));
  EXPECT_NE(robot["urdf"]["path"].get<std::string>().find("robots/go1/go1.urdf"), std::string::npos);

  const nlohmann::json& trot = inputs["policies"][1];
  EXPECT_EQ(trot["name"], "builtin:trot");
  EXPECT_EQ(trot["suite_params"]["swing_height_m"], 0.09);
  const nlohmann::json& tuning = trot["builtin"]["go1"];
  const std::string tuning_path = tuning["tuning_file"]["path"];
  EXPECT_NE(tuning_path.find("policies/builtin/params/go1.json"), std::string::npos);
  EXPECT_EQ(tuning["tuning_file"]["sha256"], Sha256Sum(tuning_path));
  // The parameters it ran with: the tuning file's trot section with the suite's override merged in.
  nlohmann::json expected = policies::builtin::LoadBuiltinParams(LOCOBENCH_SOURCE_DIR, "go1")["trot"];
  expected["swing_height_m"] = 0.09;
  EXPECT_EQ(tuning["params"], expected);
}

TEST(ProvenanceTest, NeuralPoliciesRecordTheirGraphAndSpec) {
  nlohmann::json doc = testing::SmallSuite();
  doc["policies"] = {"go1-seed"};
  const Suite suite = ParseSuite(doc, std::string(LOCOBENCH_SOURCE_DIR) + "/suites/smoke.json");
  const nlohmann::json inputs = SuiteInputs(suite, LoadSuiteResources(suite));
  const nlohmann::json& policy = inputs["policies"][0];
  EXPECT_EQ(policy["onnx"]["sha256"], Sha256Sum(policy["onnx"]["path"]));
  EXPECT_EQ(policy["policy_json"]["sha256"], Sha256Sum(policy["policy_json"]["path"]));
  EXPECT_NE(policy["onnx"]["path"].get<std::string>().find("policies/go1-seed/policy.onnx"), std::string::npos);
  EXPECT_FALSE(policy.contains("builtin"));
}

}  // namespace
}  // namespace locobench::bench
