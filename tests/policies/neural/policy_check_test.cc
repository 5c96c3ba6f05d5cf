// What `locobench policy inspect` reports: the check of a package against a robot, and the description of its model.
#include <gtest/gtest.h>

#include "common/error.h"
#include "test_util.h"
#include "policies/neural/policy_check.h"
#include "robots/robot_loader.h"

namespace locobench::policies::neural {
namespace {

using testing::PlaygroundDir;
using testing::ReadJson;
using testing::WritePackage;

TEST(PolicyCheck, PlaygroundPassesOnGo1) {
  const auto package = LoadPolicyPackage(PlaygroundDir());
  const robots::RobotModel go1 = robots::LoadRobot("go1");
  const PolicyCheck check = CheckPolicyAgainstRobot(*package, go1);
  EXPECT_TRUE(check.ok()) << (check.first_error() ? check.first_error()->message : "");
  const nlohmann::json j = PolicyCheckToJson(check);
  EXPECT_TRUE(j["ok"].get<bool>());
  EXPECT_GE(j["items"].size(), 4u);
  const std::string report = FormatPolicyReport(*package, &check);
  EXPECT_NE(report.find("continuous_actions"), std::string::npos);
  EXPECT_NE(report.find("check against the robot: ok"), std::string::npos);
}

TEST(PolicyCheck, SeedPackagePassesOnAsk1) {
  const PolicyCheck check = CheckPolicyAgainstRobot(*LoadPolicyPackage(testing::SeedDir()), robots::LoadRobot("ask1"));
  EXPECT_TRUE(check.ok()) << (check.first_error() ? check.first_error()->message : "");
}

TEST(PolicyCheck, JointNamesTheRobotLacksAreErrors) {
  nlohmann::json spec = ReadJson(PlaygroundDir() + "/policy.json");
  spec["joints"][0] = "FR_abduction_joint";
  spec["joints"][11] = "RL_knee_joint";
  const auto package = LoadPolicyPackage(WritePackage("check_bad_joints", spec, PlaygroundDir()));
  const PolicyCheck check = CheckPolicyAgainstRobot(*package, robots::LoadRobot("go1"));
  EXPECT_FALSE(check.ok());
  int errors = 0;
  for (const PolicyCheckItem& item : check.items) {
    if (item.level != PolicyCheckItem::Level::kError) continue;
    ++errors;
    EXPECT_TRUE(item.field == "joints[0]" || item.field == "joints[11]") << item.field;
  }
  EXPECT_EQ(errors, 2);
  EXPECT_NE(check.first_error()->message.find("FR_abduction_joint"), std::string::npos);
}

TEST(PolicyCheck, WrongRobotIsAWarning) {
  // The Playground policy on Ask1: same joint names, so it binds, but the robot differs from the one it names.
  const PolicyCheck check = CheckPolicyAgainstRobot(*LoadPolicyPackage(PlaygroundDir()), robots::LoadRobot("ask1"));
  ASSERT_FALSE(check.items.empty());
  EXPECT_EQ(check.items[0].field, "robot");
  EXPECT_EQ(check.items[0].level, PolicyCheckItem::Level::kWarning);
}

TEST(PolicyCheck, DescribesTensorsAndOperators) {
  const nlohmann::json j = DescribePolicyPackage(*LoadPolicyPackage(PlaygroundDir()));
  EXPECT_EQ(j["model"]["inputs"][0]["name"], "obs");
  EXPECT_EQ(j["model"]["inputs"][0]["shape"], nlohmann::json({1, 48}));
  EXPECT_EQ(j["model"]["outputs"][0]["name"], "continuous_actions");
  EXPECT_EQ(j["model"]["operators"]["Gemm"], 4);
  EXPECT_EQ(j["model"]["opset"], 11);
  EXPECT_EQ(j["spec"]["observation"][3]["term"], "joint_positions");
  EXPECT_EQ(j["spec"]["observation"][3]["first_index"], 9);
  EXPECT_EQ(j["spec"]["action"]["kp"], 35.0);
}

}  // namespace
}  // namespace locobench::policies::neural
