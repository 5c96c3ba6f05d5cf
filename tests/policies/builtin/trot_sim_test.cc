// Closed-loop checks of builtin:stand and builtin:trot in a sim::World on flat ground, driven directly at 50 Hz with
// PD at 200 Hz (the episode loop's rates). The full figures of the issue come from tests/bench/trot_walk_test.cc
// (episodes::RunEpisode); these short runs guard the controller itself. TROT_SIM_VERBOSE=1 prints per-run statistics.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "test_robots.h"
#include "policies/builtin/builtin_policy.h"
#include "sim/world.h"

namespace locobench::policies::builtin {
namespace {

struct RunStats {
  bool fell = false;
  double fell_at_s = 0.0;
  double mean_v_error_mps = 0.0;    // mean ‖v_xy − c_xy‖ in the yaw-aligned base frame, after the settle time
  double mean_yaw_error_radps = 0.0;
  double mean_height_m = 0.0;
  double max_tilt_rad = 0.0;
  Eigen::Vector2d mean_v_xy = Eigen::Vector2d::Zero();
};

bool Verbose() { return std::getenv("TROT_SIM_VERBOSE") != nullptr; }

RunStats Simulate(const robots::RobotModel& model, Policy& policy, const VelocityCommand& command, double seconds,
                  double settle_s, double yaw0_rad) {
  sim::World world(model, nullptr);
  sim::InitialState init;
  init.p_WB.z() = model.config().spawn_base_height_m;
  init.R_WB = Eigen::Quaterniond(Eigen::AngleAxisd(yaw0_rad, Eigen::Vector3d::UnitZ()));
  world.Reset(init);
  policy.Reset(7);
  RunStats stats;
  int n = 0;
  // The policy's own control rate, as bench/ runs it.
  const int decimation = std::max(1, static_cast<int>(std::lround(policy.control_dt_s() / world.config().dt_s)));
  const int steps = static_cast<int>(std::round(seconds / (decimation * world.config().dt_s)));
  for (int k = 0; k < steps; ++k) {
    const robots::RobotState& s = world.state();
    Observation obs;
    obs.time_s = s.time_s;
    obs.w_B = s.w_WB_B;
    obs.projected_gravity_B = s.projected_gravity_B();
    obs.q = s.q;
    obs.qd = s.qd;
    obs.command = command;
    obs.v_B = s.v_WB_B;
    const Action a = policy.Act(obs);
    for (int sub = 0; sub < decimation; ++sub) world.StepPd(a.q_target, a.kp, a.kd, a.tau_ff);
    const robots::RobotState& t = world.state();
    const double tilt = t.tilt_rad();
    if (std::getenv("TROT_SIM_TRACE") != nullptr && k % std::atoi(std::getenv("TROT_SIM_TRACE")) == 0) {
      const Eigen::Vector3d rpy = t.R_WB.toRotationMatrix().eulerAngles(2, 1, 0);
      std::cout << "  t " << t.time_s << " h " << t.p_WB.z() << " tilt " << tilt << " ypr " << rpy.transpose()
                << " v_B " << t.v_WB_B.transpose() << " w_B " << t.w_WB_B.transpose() << "\n";
    }
    stats.max_tilt_rad = std::max(stats.max_tilt_rad, tilt);
    // The episode loop's termination rules (robot.json): tilt, base height, contact of the listed links.
    bool forbidden_contact = false;
    for (int link : t.links_in_ground_contact) {
      const std::string& name = model.links()[static_cast<size_t>(link)].name;
      const auto& banned = model.config().termination.contact_links;
      if (std::find(banned.begin(), banned.end(), name) != banned.end()) {
        forbidden_contact = true;
        if (Verbose()) std::cout << "  " << name << " touched the ground at " << t.time_s << " s\n";
      }
    }
    if (!t.IsFinite() || tilt > model.config().termination.max_tilt_rad ||
        t.p_WB.z() < model.config().termination.min_base_height_m || forbidden_contact) {
      stats.fell = true;
      stats.fell_at_s = t.time_s;
      break;
    }
    if (t.time_s < settle_s) continue;
    // Yaw-aligned base frame.
    const Eigen::Vector3d x_B = t.R_WB * Eigen::Vector3d::UnitX();
    const double yaw = std::atan2(x_B.y(), x_B.x());
    const Eigen::Vector2d v_W = t.v_WB_W.head<2>();
    const Eigen::Vector2d v_H(std::cos(yaw) * v_W.x() + std::sin(yaw) * v_W.y(),
                              -std::sin(yaw) * v_W.x() + std::cos(yaw) * v_W.y());
    stats.mean_v_error_mps += (v_H - Eigen::Vector2d(command.vx_mps, command.vy_mps)).norm();
    stats.mean_yaw_error_radps += std::abs(t.w_WB_W.z() - command.yaw_rate_radps);
    stats.mean_height_m += t.p_WB.z();
    stats.mean_v_xy += v_H;
    ++n;
  }
  if (n > 0) {
    stats.mean_v_error_mps /= n;
    stats.mean_yaw_error_radps /= n;
    stats.mean_height_m /= n;
    stats.mean_v_xy /= n;
  }
  return stats;
}

void Print(const std::string& label, const RunStats& s) {
  if (!Verbose()) return;
  std::cout << label << ": fell " << s.fell << " (" << s.fell_at_s << " s)  |v-c| " << s.mean_v_error_mps
            << "  |w-c| " << s.mean_yaw_error_radps << "  v " << s.mean_v_xy.transpose() << "  h "
            << s.mean_height_m << "  max tilt " << s.max_tilt_rad << "\n";
}

class TrotSimTest : public ::testing::TestWithParam<testing::TestRobot> {};

std::unique_ptr<Policy> MakeTuned(const std::string& name, const robots::RobotModel& model,
                                  const nlohmann::json& extra = nlohmann::json::object()) {
  nlohmann::json params = LoadBuiltinParams(LOCOBENCH_SOURCE_DIR, model.name());
  if (!params.contains(name)) params[name] = nlohmann::json::object();
  for (auto it = extra.begin(); it != extra.end(); ++it) params[name][it.key()] = it.value();
  if (const char* env = std::getenv("TROT_SIM_PARAMS")) {
    const nlohmann::json over = nlohmann::json::parse(env);
    for (auto it = over.begin(); it != over.end(); ++it) params[name][it.key()] = it.value();
  }
  return MakeBuiltinPolicy(name, model, params);
}

TEST_P(TrotSimTest, StandHoldsTheNominalHeight) {
  if (GetParam().label == "corpus_go1") GTEST_SKIP() << "bare URDF: no standing pose";
  const auto model = testing::LoadTestRobot(GetParam());
  if (!model) GTEST_SKIP() << GetParam().path << " is not there";
  auto policy = MakeTuned("stand", *model);
  const RunStats s = Simulate(*model, *policy, {}, 4.0, 2.0, 0.3);
  Print(GetParam().label + " stand", s);
  EXPECT_FALSE(s.fell);
  EXPECT_LT(s.max_tilt_rad, 0.1);
  EXPECT_NEAR(s.mean_height_m, model->config().nominal_base_height_m, 0.15 * model->config().nominal_base_height_m);
}

TEST_P(TrotSimTest, TrotsInPlaceAndForward) {
  if (GetParam().label == "corpus_go1") GTEST_SKIP() << "bare URDF: no standing pose";
  const auto model = testing::LoadTestRobot(GetParam());
  if (!model) GTEST_SKIP() << GetParam().path << " is not there";
  double seconds = 6.0;
  if (const char* env = std::getenv("TROT_SIM_SECONDS")) seconds = std::atof(env);
  std::vector<VelocityCommand> commands{{0.0, 0.0, 0.0}, {0.6, 0.0, 0.0}};
  if (const char* env = std::getenv("TROT_SIM_COMMAND")) {
    VelocityCommand c;
    std::sscanf(env, "%lf,%lf,%lf", &c.vx_mps, &c.vy_mps, &c.yaw_rate_radps);
    commands = {c};
  }
  for (const VelocityCommand& c : commands) {
    auto policy = MakeTuned("trot", *model);
    const RunStats s = Simulate(*model, *policy, c, seconds, 2.0, 0.7);
    std::ostringstream label;
    label << GetParam().label << " trot (" << c.vx_mps << ", " << c.vy_mps << ", " << c.yaw_rate_radps << ")";
    Print(label.str(), s);
    EXPECT_FALSE(s.fell) << "fell at " << s.fell_at_s << " s";
    EXPECT_LT(s.mean_v_error_mps, 0.15);
    EXPECT_LT(s.mean_yaw_error_radps, 0.2);
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, TrotSimTest, ::testing::ValuesIn(testing::CandidateRobots()),
                         [](const ::testing::TestParamInfo<testing::TestRobot>& info) { return info.param.label; });

}  // namespace
}  // namespace locobench::policies::builtin
