// policy.json parsing (every field, every error names its field) and the observation terms as NeuralPolicy builds
// them: scale, offset, clip, noise (seeded by Reset), history oldest → newest, gait clock, contacts, height scan.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/error.h"
#include "test_util.h"
#include "tests/temp_dir.h"
#include "policies/neural/neural_policy.h"
#include "policies/neural/onnx_writer.h"
#include "robots/robot_loader.h"

namespace locobench::policies::neural {
namespace {

using nlohmann::json;
using testing::PlaygroundDir;
using testing::ReadJson;
using testing::WritePackage;

json BaseSpec() { return ReadJson(PlaygroundDir() + "/policy.json"); }

// The field named by the InputError ParsePolicySpec throws for `spec`.
std::string ErrorField(const json& spec) {
  try {
    ParsePolicySpec(spec, "policy.json", PlaygroundDir());
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "policy.json");
    return e.field();
  }
  return "(no error)";
}

TEST(PolicySpec, ParsesThePlaygroundPackage) {
  const PolicySpec spec = LoadPolicySpec(PlaygroundDir());
  EXPECT_EQ(spec.name, "playground-go1");
  EXPECT_EQ(spec.robot, "go1");
  ASSERT_EQ(spec.num_joints(), 12);
  EXPECT_EQ(spec.joints[0], "FR_hip_joint");
  ASSERT_EQ(spec.observation.size(), 7u);
  EXPECT_EQ(spec.observation[0].term, ObsTerm::kBaseLinearVelocity);
  EXPECT_EQ(spec.observation[6].term, ObsTerm::kVelocityCommand);
  EXPECT_EQ(spec.observation_size(), 48);
  EXPECT_DOUBLE_EQ(spec.action.scale(0), 0.5);
  EXPECT_DOUBLE_EQ(spec.action.kp(0), 35.0);
  EXPECT_DOUBLE_EQ(spec.action.kd(0), 0.5);
  EXPECT_FALSE(spec.action.offset.has_value());
  EXPECT_EQ(spec.model.input, "obs");
  EXPECT_EQ(spec.model.output, "continuous_actions");
  EXPECT_TRUE(std::filesystem::exists(spec.model.onnx_path));
  EXPECT_EQ(PolicySpecToJson(spec)["observation_size"], 48);
}

TEST(PolicySpec, ErrorsNameTheField) {
  json s = BaseSpec();
  s.erase("robot");
  EXPECT_EQ(ErrorField(s), "robot");
  s = BaseSpec();
  s["schema_version"] = 2;
  EXPECT_EQ(ErrorField(s), "schema_version");
  s = BaseSpec();
  s["observation"][2]["term"] = "imu_quaternion";
  EXPECT_EQ(ErrorField(s), "observation[2].term");
  s = BaseSpec();
  s["observation"][1]["scale"] = {1.0, 2.0};
  EXPECT_EQ(ErrorField(s), "observation[1].scale");
  s = BaseSpec();
  s["observation"][3]["history"] = 0;
  EXPECT_EQ(ErrorField(s), "observation[3].history");
  s = BaseSpec();
  s["observation"][0]["clip"] = {1.0, -1.0};
  EXPECT_EQ(ErrorField(s), "observation[0].clip");
  s = BaseSpec();
  s["observation"][0]["noise"] = -0.1;
  EXPECT_EQ(ErrorField(s), "observation[0].noise");
  s = BaseSpec();
  s["joints"][5] = s["joints"][4];
  EXPECT_EQ(ErrorField(s), "joints[5]");
  s = BaseSpec();
  s["default_joint_positions"] = {0.1, 0.9};
  EXPECT_EQ(ErrorField(s), "default_joint_positions");
  s = BaseSpec();
  s["action"]["scale"] = "big";
  EXPECT_EQ(ErrorField(s), "action.scale");
  s = BaseSpec();
  s["action"]["offset"] = "home";
  EXPECT_EQ(ErrorField(s), "action.offset");
  s = BaseSpec();
  s["action"]["kp"] = -3.0;
  EXPECT_EQ(ErrorField(s), "action.kp");
  s = BaseSpec();
  s["control_dt_s"] = 0.0;
  EXPECT_EQ(ErrorField(s), "control_dt_s");
  s = BaseSpec();
  s["model"]["onnx"] = "missing.onnx";
  EXPECT_EQ(ErrorField(s), "model.onnx");
  EXPECT_THROW(LoadPolicySpec("/nonexistent/policy.json"), InputError);
}

TEST(PolicySpec, PerJointValuesByName) {
  json s = BaseSpec();
  json by_name = json::object();
  for (size_t k = 0; k < s["joints"].size(); ++k) by_name[s["joints"][k].get<std::string>()] = 0.01 * double(k);
  s["default_joint_positions"] = by_name;
  s["action"]["kp"] = by_name;
  const PolicySpec spec = ParsePolicySpec(s, "policy.json", PlaygroundDir());
  ASSERT_TRUE(spec.default_joint_positions.has_value());
  EXPECT_DOUBLE_EQ((*spec.default_joint_positions)(7), 0.07);
  EXPECT_DOUBLE_EQ(spec.action.kp(7), 0.07);
  by_name["FL_elbow_joint"] = 1.0;
  s["default_joint_positions"] = by_name;
  EXPECT_EQ(ErrorField(s), "default_joint_positions.FL_elbow_joint");
}

// A model whose action is the first 12 observation values, so the observation can be read back from the action.
std::string WriteEchoModel(const std::string& dir, int n_obs) {
  OnnxGraphBuilder g("echo", 13);
  g.AddInput("obs", {1, n_obs});
  const std::string starts = g.AddInitializerInt64("starts", {1}, {0});
  const std::string ends = g.AddInitializerInt64("ends", {1}, {12});
  const std::string axes = g.AddInitializerInt64("axes", {1}, {1});
  g.AddNode("Slice", "echo", {"obs", starts, ends, axes}, 1, {}, {"actions"});
  g.AddOutput("actions", {1, 12});
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/echo.onnx";
  g.Save(path);
  return path;
}

class ShapedTermsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    spec_ = {{"schema_version", 1},
             {"robot", "go1"},
             {"joints", BaseSpec()["joints"]},
             {"observation",
              {{{"term", "base_angular_velocity"}, {"scale", 0.25}, {"history", 3}},  // [0, 9)
               {{"term", "velocity_command"}, {"scale", {2.0, 2.0, 0.25}}, {"clip", 0.5}},  // [9, 12)
               {{"term", "gait_clock"}},                                                // [12, 20)
               {{"term", "foot_contacts"}},                                             // [20, 24)
               {{"term", "joint_velocities"}, {"noise", 1.5}, {"scale", 0.05}},         // [24, 36)
               {{"term", "height_scan"}, {"offset", -0.5}, {"scale", 5.0}, {"clip", 5.0}},  // [36, 223)
               {{"term", "gait_parameters"}}}},                                         // [223, 227)
             {"action", {{"scale", 0.25}, {"clip", 0.3}}},
             {"control_dt_s", 0.02},
             {"model", {{"onnx", "echo.onnx"}}}};
    const std::string dir = locobench::testing::UniqueTempDir("shaped-policy").string();
    WriteEchoModel(dir, 227);
    std::ofstream(dir + "/policy.json") << spec_.dump(2);
    package_ = LoadPolicyPackage(dir);
    robot_ = std::make_unique<robots::RobotModel>(robots::LoadRobot("go1"));
  }

  Observation Obs(double w_z) const {
    Observation obs;
    obs.q = robot_->config().default_q;
    obs.qd = Eigen::VectorXd::LinSpaced(robot_->nq(), 1.0, 12.0);
    obs.w_B = Eigen::Vector3d(0.4, -0.8, w_z);
    obs.command = {0.1, 0.6, 2.0};
    obs.foot_contacts = {true, false, false, true};
    obs.height_scan = Eigen::VectorXd::Constant(187, 0.3);
    obs.height_scan(5) = 2.0;  // far above the terrain: clipped
    obs.gait.frequency_hz = 2.5;
    return obs;
  }

  json spec_;
  std::shared_ptr<const PolicyPackage> package_;
  std::unique_ptr<robots::RobotModel> robot_;
};

TEST_F(ShapedTermsTest, ScaleOffsetClipAndHistory) {
  NeuralPolicy policy(package_, *robot_, {.observation_noise = false});
  policy.Reset(1);
  policy.Act(Obs(1.0));
  std::vector<float> x = policy.last_network_input();
  ASSERT_EQ(x.size(), 227u);
  // The first frame fills the whole history.
  for (int f = 0; f < 3; ++f) EXPECT_FLOAT_EQ(x[static_cast<size_t>(3 * f + 2)], 0.25f);
  // Command: scaled then clipped at ±0.5.
  EXPECT_FLOAT_EQ(x[9], 0.2f);
  EXPECT_FLOAT_EQ(x[10], 0.5f);
  EXPECT_FLOAT_EQ(x[11], 0.5f);
  // Contacts FL, FR, RL, RR.
  EXPECT_EQ(x[20], 1.0f);
  EXPECT_EQ(x[21], 0.0f);
  EXPECT_EQ(x[23], 1.0f);
  // Joint velocities in policy order, scaled.
  const int fr_hip = robot_->joints()[static_cast<size_t>(*robot_->FindJoint("FR_hip_joint"))].q_index;
  EXPECT_NEAR(x[24], 0.05 * (fr_hip + 1.0), 1e-6);
  // Height scan: 5 · (0.3 − 0.5) = −1; 5 · (2.0 − 0.5) clipped at 5.
  EXPECT_FLOAT_EQ(x[36], -1.0f);
  EXPECT_FLOAT_EQ(x[36 + 5], 5.0f);
  // Gait parameters: frequency, stance ratio, body height, swing height.
  EXPECT_FLOAT_EQ(x[223], 2.5f);
  EXPECT_FLOAT_EQ(x[224], 0.5f);
  // A body height of 0 ("the robot's nominal height") is given as that height, as training gives it.
  EXPECT_FLOAT_EQ(x[225], static_cast<float>(robot_->config().nominal_base_height_m));
  EXPECT_FLOAT_EQ(x[226], 0.08f);

  // Two more frames: history is oldest → newest.
  policy.Act(Obs(2.0));
  policy.Act(Obs(3.0));
  x = policy.last_network_input();
  EXPECT_FLOAT_EQ(x[2], 0.25f * 1.0f);
  EXPECT_FLOAT_EQ(x[5], 0.25f * 2.0f);
  EXPECT_FLOAT_EQ(x[8], 0.25f * 3.0f);
  policy.Act(Obs(4.0));
  EXPECT_FLOAT_EQ(policy.last_network_input()[2], 0.5f);
  EXPECT_FLOAT_EQ(policy.last_network_input()[8], 1.0f);
}

TEST_F(ShapedTermsTest, ActionScaleAndClip) {
  NeuralPolicy policy(package_, *robot_, {.observation_noise = false});
  policy.Reset(1);
  // Actions are obs[0..11]: w_B history (0.1, −0.2, 0.25) × 3, then command (0.2, 0.5, 0.5).
  const Action a = policy.Act(Obs(1.0));
  EXPECT_NEAR(a.raw(0), 0.1, 1e-6);
  EXPECT_NEAR(a.raw(1), -0.2, 1e-6);
  EXPECT_NEAR(a.raw(2), 0.25, 1e-6);
  EXPECT_NEAR(a.raw(10), 0.3, 1e-6);  // clipped at 0.3
  const int i = policy.binding().q_index[10];
  EXPECT_NEAR(a.q_target(i), robot_->config().default_q(i) + 0.25 * 0.3, 1e-6);
  // No gains in the spec: the robot's.
  EXPECT_DOUBLE_EQ(a.kp(i), robot_->config().kp(i));
  EXPECT_DOUBLE_EQ(a.kd(i), robot_->config().kd(i));
}

TEST_F(ShapedTermsTest, NoiseIsSeededByReset) {
  NeuralPolicy a(package_, *robot_), b(package_, *robot_);
  a.Reset(42);
  b.Reset(42);
  a.Act(Obs(1.0));
  b.Act(Obs(1.0));
  EXPECT_EQ(a.last_network_input(), b.last_network_input());
  const std::vector<float> first = a.last_network_input();
  a.Reset(43);
  a.Act(Obs(1.0));
  EXPECT_NE(a.last_network_input(), first);
  // Noise stays within its bound (±1.5 rad/s, scaled by 0.05) and only on the noisy term.
  const int fr_hip = robot_->joints()[static_cast<size_t>(*robot_->FindJoint("FR_hip_joint"))].q_index;
  EXPECT_LE(std::abs(first[24] - 0.05 * (fr_hip + 1.0)), 0.05 * 1.5 + 1e-6);
  EXPECT_NE(std::abs(first[24] - 0.05 * (fr_hip + 1.0)), 0.0);
  EXPECT_FLOAT_EQ(first[9], 0.2f);
}

TEST_F(ShapedTermsTest, GaitClockAdvancesWithFrequency) {
  NeuralPolicy policy(package_, *robot_, {.observation_noise = false});
  policy.Reset(0);
  policy.Act(Obs(0.0));
  const std::vector<float> x = policy.last_network_input();
  // The gait clock's start rule (policies/gait_clock.h): the first step advances, then reads, g = dt·f = 0.05.
  // Trot (0.5, 0, 0), stance ratio 0.5 (no warp): FL phase 0.55, FR 0.05, RL 0.05, RR 0.55.
  const double pi = std::numbers::pi;
  EXPECT_NEAR(x[12], std::sin(2 * pi * 0.55), 1e-6);  // sin FL
  EXPECT_NEAR(x[13], std::sin(2 * pi * 0.05), 1e-6);  // sin FR
  EXPECT_NEAR(x[16], std::cos(2 * pi * 0.55), 1e-6);  // cos FL
  EXPECT_NEAR(x[19], std::cos(2 * pi * 0.55), 1e-6);  // cos RR
  EXPECT_NEAR(policy.gait_clock().clock(), 0.02 * 2.5, 1e-12);
  policy.Act(Obs(0.0));
  EXPECT_NEAR(policy.last_network_input()[13], std::sin(2 * pi * 0.1), 1e-6);  // sin FR at g = 0.1
  policy.Reset(0);
  EXPECT_EQ(policy.gait_clock().clock(), 0.0);
}

}  // namespace
}  // namespace locobench::policies::neural
