// NeuralPolicy on the Playground Go1 package and our Go1: joints mapped by name, the observation laid out as declared,
// the action mapped back as home + 0.5 · a with the declared gains, history, noise and gait clock.
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"
#include "test_util.h"
#include "policies/neural/neural_policy.h"
#include "robots/robot_loader.h"

namespace locobench::policies::neural {
namespace {

using testing::PlaygroundDir;
using testing::ReadJson;
using testing::WritePackage;

class NeuralPolicyTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { go1_ = new robots::RobotModel(robots::LoadRobot("go1")); }
  static void TearDownTestSuite() {
    delete go1_;
    go1_ = nullptr;
  }
  static const robots::RobotModel& go1() { return *go1_; }

  // A state with every value distinct, so a mix-up of joints or terms shows.
  Observation DistinctObservation() const {
    Observation obs;
    const int nq = go1().nq();
    obs.q.resize(nq);
    obs.qd.resize(nq);
    for (int i = 0; i < nq; ++i) {
      obs.q(i) = go1().config().default_q(i) + 0.01 * (i + 1);
      obs.qd(i) = -0.1 * (i + 1);
    }
    obs.v_B = Eigen::Vector3d(0.4, -0.05, 0.01);
    obs.w_B = Eigen::Vector3d(0.02, -0.03, 0.3);
    obs.projected_gravity_B = Eigen::Vector3d(0.05, -0.02, -0.998).normalized();
    obs.command = {0.5, 0.1, -0.2};
    return obs;
  }

  static robots::RobotModel* go1_;
};
robots::RobotModel* NeuralPolicyTest::go1_ = nullptr;

int QIndex(const robots::RobotModel& robot, const std::string& joint) {
  return robot.joints()[static_cast<size_t>(*robot.FindJoint(joint))].q_index;
}

TEST_F(NeuralPolicyTest, PlaygroundJointsMapByName) {
  NeuralPolicy policy(LoadPolicyPackage(PlaygroundDir()), go1());
  const PolicyBinding& b = policy.binding();
  ASSERT_EQ(b.q_index.size(), 12u);
  EXPECT_EQ(b.q_index[0], QIndex(go1(), "FR_hip_joint"));
  EXPECT_EQ(b.q_index[3], QIndex(go1(), "FL_hip_joint"));
  EXPECT_EQ(b.q_index[8], QIndex(go1(), "RR_calf_joint"));
  EXPECT_EQ(b.q_index[11], QIndex(go1(), "RL_calf_joint"));
  EXPECT_DOUBLE_EQ(b.default_q_policy(0), 0.1);   // Playground home, not our robot.json default (−0.1 on FR hip)
  EXPECT_DOUBLE_EQ(b.default_q_policy(3), -0.1);
  EXPECT_DOUBLE_EQ(b.default_q_policy(2), -1.8);
  EXPECT_DOUBLE_EQ(policy.control_dt_s(), 0.02);
}

TEST_F(NeuralPolicyTest, PlaygroundObservationLayout) {
  NeuralPolicy policy(LoadPolicyPackage(PlaygroundDir()), go1());
  policy.Reset(3);
  const Observation obs = DistinctObservation();
  policy.Act(obs);
  const std::vector<float>& x = policy.last_network_input();
  ASSERT_EQ(x.size(), 48u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_FLOAT_EQ(x[static_cast<size_t>(k)], static_cast<float>(obs.v_B(k)));
    EXPECT_FLOAT_EQ(x[static_cast<size_t>(3 + k)], static_cast<float>(obs.w_B(k)));
    EXPECT_FLOAT_EQ(x[static_cast<size_t>(6 + k)], static_cast<float>(obs.projected_gravity_B(k)));
  }
  // Joint terms in FR, FL, RR, RL order, positions relative to the Playground home.
  const std::vector<std::string> names = policy.package().spec.joints;
  for (int k = 0; k < 12; ++k) {
    const int i = QIndex(go1(), names[static_cast<size_t>(k)]);
    EXPECT_NEAR(x[static_cast<size_t>(9 + k)], obs.q(i) - policy.binding().default_q_policy(k), 1e-6) << names[k];
    EXPECT_NEAR(x[static_cast<size_t>(21 + k)], obs.qd(i), 1e-6) << names[k];
    EXPECT_EQ(x[static_cast<size_t>(33 + k)], 0.0f);  // no previous action at the first step
  }
  EXPECT_FLOAT_EQ(x[45], 0.5f);
  EXPECT_FLOAT_EQ(x[46], 0.1f);
  EXPECT_FLOAT_EQ(x[47], -0.2f);
}

TEST_F(NeuralPolicyTest, PlaygroundActionIsHomePlusHalfTheOutput) {
  const auto package = LoadPolicyPackage(PlaygroundDir());
  NeuralPolicy policy(package, go1());
  policy.Reset(0);
  const Observation obs = DistinctObservation();
  const Action a = policy.Act(obs);
  // The same network input evaluated directly.
  OnnxSession direct(package->model);
  const std::vector<float> out = direct.Evaluate(policy.last_network_input());
  ASSERT_EQ(a.raw.size(), 12);
  ASSERT_EQ(a.q_target.size(), go1().nq());
  for (int k = 0; k < 12; ++k) {
    const int i = policy.binding().q_index[static_cast<size_t>(k)];
    EXPECT_NEAR(a.raw(k), out[static_cast<size_t>(k)], 1e-7);
    EXPECT_NEAR(a.q_target(i), policy.binding().default_q_policy(k) + 0.5 * a.raw(k), 1e-12);
    EXPECT_DOUBLE_EQ(a.kp(i), 35.0);
    EXPECT_DOUBLE_EQ(a.kd(i), 0.5);
    EXPECT_DOUBLE_EQ(a.tau_ff(i), 0.0);
    EXPECT_LE(std::abs(a.raw(k)), 1.0);  // tanh output
  }
  // The next step sees this action as its last action.
  policy.Act(obs);
  for (int k = 0; k < 12; ++k) {
    EXPECT_FLOAT_EQ(policy.last_network_input()[static_cast<size_t>(33 + k)], static_cast<float>(a.raw(k)));
  }
  // Reset clears it.
  policy.Reset(0);
  const Action again = policy.Act(obs);
  EXPECT_TRUE(again.q_target.isApprox(a.q_target, 1e-12));
}

TEST_F(NeuralPolicyTest, RequiredTermsFollowTheSpec) {
  NeuralPolicy policy(LoadPolicyPackage(PlaygroundDir()), go1());
  const std::vector<ObsTerm> terms = policy.required_terms();
  auto has = [&](ObsTerm t) { return std::find(terms.begin(), terms.end(), t) != terms.end(); };
  EXPECT_TRUE(has(ObsTerm::kBaseLinearVelocity));
  EXPECT_TRUE(has(ObsTerm::kBaseAngularVelocity));
  EXPECT_TRUE(has(ObsTerm::kProjectedGravity));
  EXPECT_TRUE(has(ObsTerm::kJointPositions));
  EXPECT_TRUE(has(ObsTerm::kJointVelocities));
  EXPECT_TRUE(has(ObsTerm::kVelocityCommand));
  EXPECT_FALSE(has(ObsTerm::kHeightScan));
  EXPECT_FALSE(has(ObsTerm::kGaitClock));
}

// A package with history, scales, offsets, clips, noise, a gait clock, contacts and a height scan on a tiny model.
nlohmann::json ShapedSpec(const std::string& onnx) {
  return {{"schema_version", 1},
          {"robot", "go1"},
          {"joints", ReadJson(PlaygroundDir() + "/policy.json")["joints"]},
          {"observation",
           {{{"term", "base_angular_velocity"}, {"scale", 0.25}, {"history", 3}},
            {{"term", "velocity_command"}, {"scale", {2.0, 2.0, 0.25}}, {"clip", 0.5}},
            {{"term", "gait_clock"}},
            {{"term", "foot_contacts"}},
            {{"term", "joint_velocities"}, {"noise", 1.5}, {"scale", 0.05}},
            {{"term", "height_scan"}, {"offset", -0.5}, {"scale", 5.0}, {"clip", 5.0}}}},
          {"action", {{"scale", 0.25}, {"clip", 0.3}}},
          {"control_dt_s", 0.02},
          {"model", {{"onnx", onnx}, {"output", "continuous_actions"}}}};
}

TEST_F(NeuralPolicyTest, WrongInputSizeIsAnInputError) {
  // The shaped spec gives 9 + 3 + 8 + 4 + 12 + 187 = 223 values; the Playground model takes 48.
  const std::string dir = WritePackage("wrong_size", ShapedSpec("go1_policy.onnx"), PlaygroundDir());
  try {
    LoadPolicyPackage(dir);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "observation");
    EXPECT_NE(std::string(e.what()).find("223"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("48"), std::string::npos) << e.what();
  }
}

TEST_F(NeuralPolicyTest, UnknownJointNameIsAnInputError) {
  nlohmann::json spec = ReadJson(PlaygroundDir() + "/policy.json");
  spec["joints"][4] = "FL_knee_joint";
  const auto package = LoadPolicyPackage(WritePackage("bad_joint", spec, PlaygroundDir()));
  try {
    NeuralPolicy policy(package, go1());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "joints[4]");
    EXPECT_NE(std::string(e.what()).find("no joint 'FL_knee_joint'"), std::string::npos) << e.what();
  }
}

TEST_F(NeuralPolicyTest, WrongOutputNameIsAnInputError) {
  nlohmann::json spec = ReadJson(PlaygroundDir() + "/policy.json");
  spec["model"]["output"] = "actions";
  try {
    LoadPolicyPackage(WritePackage("bad_output", spec, PlaygroundDir()));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "model.output");
    EXPECT_NE(std::string(e.what()).find("continuous_actions"), std::string::npos) << e.what();
  }
}

TEST_F(NeuralPolicyTest, CorruptOnnxInAPackageIsAnInputError) {
  const std::filesystem::path dir = WritePackage("corrupt", ReadJson(PlaygroundDir() + "/policy.json"), "");
  std::ofstream(dir / "go1_policy.onnx") << "this is not a protobuf";
  nlohmann::json spec = ReadJson(PlaygroundDir() + "/policy.json");
  std::ofstream(dir / "policy.json") << spec.dump();
  try {
    LoadPolicyPackage(dir.string());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(e.file().find("go1_policy.onnx"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace locobench::policies::neural
