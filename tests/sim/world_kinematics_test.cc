// Bullet's multibody and RobotModel's forward kinematics must describe the same robot.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>

#include "../robots/test_paths.h"
#include "robots/kinematics.h"
#include "robots/robot_loader.h"
#include "sim/world.h"
#include "tests/temp_dir.h"

namespace locobench::sim {
namespace {

using robots::RobotModel;

std::vector<RobotModel> ModelsUnderTest() {
  std::vector<RobotModel> models;
  robots::LoadOptions options;
  options.package_dirs = testing::CorpusPackages();
  options.load_visual_meshes = false;
  if (testing::HaveSharedCorpus()) {
    for (const auto& robot : testing::CorpusRobots()) {
      models.push_back(robots::LoadRobot(testing::SharedDir() + "/urdf-corpus/" + robot.urdf, options));
    }
  }
  for (const std::string name : {"go1", "ask1"}) {
    if (std::filesystem::exists(robots::BuiltinRobotsDir() + "/" + name + "/robot.json")) {
      models.push_back(robots::LoadRobot(name, options));
    }
  }
  return models;
}

// Uniform in the joint's range (±π for continuous joints).
Eigen::VectorXd RandomConfiguration(const RobotModel& model, std::mt19937_64* rng) {
  Eigen::VectorXd q(model.nq());
  for (const auto& joint : model.joints()) {
    const double lower = std::isfinite(joint.lower) ? joint.lower : -M_PI;
    const double upper = std::isfinite(joint.upper) ? joint.upper : M_PI;
    q[joint.q_index] = std::uniform_real_distribution<double>(lower, upper)(*rng);
  }
  return q;
}

void ExpectSameKinematics(const RobotModel& model, std::mt19937_64* rng) {
  World world(model, nullptr);
  double max_foot_error_m = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    InitialState initial;
    initial.q = RandomConfiguration(model, rng);
    initial.p_WB = Eigen::Vector3d(0.3, -0.2, 1.0);
    initial.R_WB = Eigen::Quaterniond(Eigen::Vector4d::Random()).normalized();
    world.Reset(initial);
    Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
    X_WB.linear() = initial.R_WB.toRotationMatrix();
    X_WB.translation() = initial.p_WB;
    const auto X_WL = robots::ComputeLinkPoses(model, X_WB, initial.q);
    ASSERT_EQ(X_WL.size(), world.link_poses().size());
    for (size_t i = 0; i < X_WL.size(); ++i) {
      EXPECT_LT((X_WL[i].translation() - world.link_poses()[i].translation()).norm(), 1e-9) << model.links()[i].name;
      EXPECT_LT((X_WL[i].linear() - world.link_poses()[i].linear()).norm(), 1e-9) << model.links()[i].name;
    }
    for (int foot = 0; foot < 4; ++foot) {
      const Eigen::Vector3d p_WF = robots::FramePose(model, X_WL, model.foot_frame(foot)).translation();
      const double error_m = (p_WF - world.state().p_WF[static_cast<size_t>(foot)]).norm();
      max_foot_error_m = std::max(max_foot_error_m, error_m);
      EXPECT_LT(error_m, 1e-9) << model.name() << " foot " << foot;
    }
    EXPECT_LT((world.state().q - initial.q).norm(), 1e-12);
  }
  std::cout << model.name() << ": largest foot position difference, Bullet vs RobotModel: " << max_foot_error_m
            << " m\n";
}

TEST(WorldKinematicsTest, BulletAndModelForwardKinematicsAgree) {
  std::mt19937_64 rng(7);
  const auto models = ModelsUnderTest();
  if (models.empty()) GTEST_SKIP() << "no robots to test";
  for (const RobotModel& model : models) {
    SCOPED_TRACE(model.name());
    ExpectSameKinematics(model, &rng);
  }
}

// Prismatic and continuous joints, a rotated inertia and a fixed child, none of which the quadrupeds have.
TEST(WorldKinematicsTest, PrismaticAndContinuousJointsAgree) {
  const std::string urdf = R"(<?xml version="1.0"?>
<robot name="joints">
  <link name="base"><inertial><origin xyz="0.05 0 0" rpy="0.3 0.2 0.1"/><mass value="3"/>
    <inertia ixx="0.03" ixy="0.001" ixz="0" iyy="0.02" iyz="0.002" izz="0.01"/></inertial></link>
  <joint name="slide" type="prismatic"><parent link="base"/><child link="slider"/>
    <origin xyz="0.1 0.2 0.0" rpy="0 0.5 0"/><axis xyz="1 1 0"/><limit lower="-0.2" upper="0.3" effort="50" velocity="1"/></joint>
  <link name="slider"><inertial><origin xyz="0.02 -0.01 0.03" rpy="0.1 0 0.4"/><mass value="1"/>
    <inertia ixx="0.002" ixy="0" ixz="0.0001" iyy="0.003" iyz="0" izz="0.004"/></inertial>
    <collision><geometry><box size="0.1 0.05 0.05"/></geometry></collision></link>
  <joint name="spin" type="continuous"><parent link="slider"/><child link="wheel"/>
    <origin xyz="0 0 -0.1" rpy="0.2 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="wheel"><inertial><origin xyz="0.01 0 0"/><mass value="0.5"/>
    <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.002"/></inertial>
    <collision><geometry><cylinder radius="0.05" length="0.02"/></geometry></collision></link>
  <joint name="tip_fixed" type="fixed"><parent link="wheel"/><child link="tip_foot"/><origin xyz="0.05 0 0"/></joint>
  <link name="tip_foot"><collision><geometry><sphere radius="0.01"/></geometry></collision></link>
</robot>)";
  const auto path = locobench::testing::UniqueTempDir("joints") / "joints.urdf";
  std::ofstream(path) << urdf;
  robots::RobotConfig config;
  config.foot_frames = {"tip_foot", "tip_foot", "tip_foot", "tip_foot"};
  const RobotModel model = robots::LoadUrdf(path.string(), config);
  std::mt19937_64 rng(11);
  ExpectSameKinematics(model, &rng);
}

}  // namespace
}  // namespace locobench::sim
