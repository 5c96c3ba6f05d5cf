// builtin:stand and builtin:trot without a simulator: parameters, declared observations, and actions that make sense.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "common/error.h"
#include "policies/builtin/builtin_policy.h"
#include "policies/builtin/leg_ik.h"
#include "policies/builtin/trot_params.h"
#include "policies/builtin/trot_policy.h"
#include "robots/kinematics.h"
#include "terrains/heightfield.h"
#include "test_robots.h"
#include "test_terrains.h"

namespace locobench::policies::builtin {
namespace {

TEST(TrotParams, JsonOverridesAndRejectsUnknownKeys) {
  TrotParams p;
  FromJson(nlohmann::json::parse(R"({"frequency_hz": 2.5, "body": {"kp_height": 100}, "privileged": true})"), &p);
  EXPECT_DOUBLE_EQ(p.frequency_hz, 2.5);
  EXPECT_DOUBLE_EQ(p.body.kp_height, 100.0);
  EXPECT_TRUE(p.privileged);
  EXPECT_DOUBLE_EQ(p.stance_ratio, 0.5);  // untouched default
  EXPECT_THROW(FromJson(nlohmann::json::parse(R"({"frequency": 2.5})"), &p, "x.json"), InputError);
  EXPECT_THROW(FromJson(nlohmann::json::parse(R"({"body": {"kp": 1}})"), &p), InputError);
  EXPECT_THROW(FromJson(nlohmann::json::parse(R"({"stance_ratio": 1.5})"), &p), InputError);
  EXPECT_THROW(FromJson(nlohmann::json::parse(R"({"frequency_hz": "fast"})"), &p), InputError);
  try {
    FromJson(nlohmann::json::parse(R"({"body": {"kp": 1}})"), &p, "go1.json");
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "go1.json: trot.body.kp: unknown field (known: kd_attitude, kd_height, kd_velocity, kd_yaw_rate, "
              "kp_attitude, kp_height)");
  }
  // Round trip.
  TrotParams q;
  FromJson(ToJson(p), &q);
  EXPECT_EQ(ToJson(q), ToJson(p));
}

TEST(TrotParams, ShippedTuningFilesParse) {
  for (const char* robot : {"go1", "ask1"}) {
    const nlohmann::json j = LoadBuiltinParams(LOCOBENCH_SOURCE_DIR, robot);
    ASSERT_TRUE(j.contains("trot")) << robot;
    TrotParams t;
    FromJson(j["trot"], &t, robot);
    StandParams s;
    if (j.contains("stand")) FromJson(j["stand"], &s, robot);
  }
}

class BuiltinPolicyTest : public ::testing::TestWithParam<testing::TestRobot> {};

// An observation of the robot standing still at its default pose, level.
TrotParams ParseTrotParams(const nlohmann::json& json) {
  TrotParams params;
  FromJson(json, &params);
  return params;
}

// Flat ground at z = 0, 2 × 2 m about the origin on 0.01 m cells.
terrains::Heightfield FlatField() {
  return testing::MakeField(201, 201, 0.01, Eigen::Vector2d(-1.0, -1.0), [](double, double) { return 0.0; });
}

Observation StandingObservation(const robots::RobotModel& model) {
  Observation obs;
  obs.q = model.config().default_q;
  obs.qd = Eigen::VectorXd::Zero(model.nq());
  return obs;
}

// Potential energy of every link's weight at pose q, base level at the origin [J].
double PotentialEnergy(const robots::RobotModel& model, const Eigen::VectorXd& q) {
  const auto X_WL = robots::ComputeLinkPoses(model, Eigen::Isometry3d::Identity(), q);
  double v = 0.0;
  for (size_t l = 0; l < X_WL.size(); ++l) v += model.links()[l].mass_kg * 9.81 * (X_WL[l] * model.links()[l].p_LCom).z();
  return v;
}

TEST_P(BuiltinPolicyTest, StandCarriesTheWeight) {
  const auto model = testing::LoadTestRobot(GetParam());
  if (!model) GTEST_SKIP() << GetParam().path << " is not there";
  auto policy = MakeBuiltinPolicy("builtin:stand", *model, nlohmann::json());
  policy->Reset(1);
  // A bent pose (a bare URDF's default pose has straight legs, where vertical forces need no torque).
  Observation obs = StandingObservation(*model);
  for (int foot = 0; foot < 4; ++foot) {
    const LegGeometry leg = ExtractLegGeometry(*model, foot);
    const double bent[3] = {0.0, 0.8, -1.5};
    for (int k = 0; k < 3; ++k) obs.q[leg.q_index[static_cast<size_t>(k)]] = bent[k] * leg.axis_sign[static_cast<size_t>(k)];
  }
  const Action a = policy->Act(obs);
  EXPECT_EQ(a.q_target, model->config().default_q);
  // Static equilibrium: τ = ∂V/∂q − Σ J_footᵀ f. ∂V/∂q by central differences, independent of the policy's Jacobians;
  // then each leg's foot force from its three joints. The feet carry m g, vertically.
  Eigen::VectorXd dV = Eigen::VectorXd::Zero(model->nq());
  for (int i = 0; i < model->nq(); ++i) {
    Eigen::VectorXd qp = obs.q, qm = obs.q;
    qp[i] += 1e-6;
    qm[i] -= 1e-6;
    dV[i] = (PotentialEnergy(*model, qp) - PotentialEnergy(*model, qm)) / 2e-6;
  }
  const Eigen::VectorXd pushed = dV - a.tau_ff;  // = Σ J_footᵀ f
  const auto X_BL = robots::ComputeLinkPoses(*model, Eigen::Isometry3d::Identity(), obs.q);
  Eigen::Vector3d total_f = Eigen::Vector3d::Zero();
  for (int foot = 0; foot < 4; ++foot) {
    const LegGeometry leg = ExtractLegGeometry(*model, foot);
    const Eigen::Matrix3Xd J = robots::FramePositionJacobian(*model, X_BL, model->foot_frame(foot));
    Eigen::Matrix3d J_leg;
    Eigen::Vector3d tau;
    for (int k = 0; k < 3; ++k) {
      J_leg.col(k) = J.col(leg.q_index[static_cast<size_t>(k)]);
      tau[k] = pushed[leg.q_index[static_cast<size_t>(k)]];
    }
    total_f += J_leg.transpose().colPivHouseholderQr().solve(tau);
  }
  const double weight_N = model->total_mass_kg() * 9.81;
  EXPECT_NEAR(total_f.z(), weight_N, 1e-4 * weight_N);
  EXPECT_NEAR(total_f.x(), 0.0, 1e-4 * weight_N);
  EXPECT_NEAR(total_f.y(), 0.0, 1e-4 * weight_N);
}

TEST_P(BuiltinPolicyTest, TrotDeclaresProprioceptionOnlyUnlessPrivileged) {
  const auto model = testing::LoadTestRobot(GetParam());
  if (!model) GTEST_SKIP() << GetParam().path << " is not there";
  auto policy = MakeBuiltinPolicy("trot", *model, nlohmann::json::object());
  for (ObsTerm t : policy->required_terms()) {
    EXPECT_NE(t, ObsTerm::kBaseLinearVelocity);
    EXPECT_NE(t, ObsTerm::kHeightScan);
    EXPECT_NE(t, ObsTerm::kFootContacts);
  }
  auto privileged = MakeBuiltinPolicy("trot", *model, nlohmann::json::parse(R"({"privileged": true})"));
  const auto terms = privileged->required_terms();
  EXPECT_NE(std::find(terms.begin(), terms.end(), ObsTerm::kBaseLinearVelocity), terms.end());
  EXPECT_THROW(MakeBuiltinPolicy("gallop", *model, nlohmann::json()), InputError);
}

TEST_P(BuiltinPolicyTest, TrotStepsThroughAGaitCycleWithFiniteBoundedActions) {
  const auto model = testing::LoadTestRobot(GetParam());
  if (!model) GTEST_SKIP() << GetParam().path << " is not there";
  // Flat ground assumed: no slope estimate (the joints "track perfectly" here, with no ground to press on).
  auto policy = MakeBuiltinPolicy(
      "trot", *model, nlohmann::json::parse(R"({"stand_time_s": 0.0, "estimate_ground_slope": false})"));
  auto* trot = dynamic_cast<TrotPolicy*>(policy.get());
  ASSERT_NE(trot, nullptr);
  policy->Reset(3);
  Observation obs = StandingObservation(*model);
  obs.command = {0.5, 0.0, 0.0};
  int swing_steps = 0;
  for (int k = 0; k < 50; ++k) {  // one second: two gait cycles at 2 Hz
    const Action a = policy->Act(obs);
    ASSERT_TRUE(a.q_target.allFinite() && a.tau_ff.allFinite() && a.kp.allFinite() && a.kd.allFinite());
    for (int j = 0; j < model->nq(); ++j) {
      EXPECT_GE(a.q_target[j], model->joints()[static_cast<size_t>(j)].lower - 1e-12);
      EXPECT_LE(a.q_target[j], model->joints()[static_cast<size_t>(j)].upper + 1e-12);
    }
    const auto& s = trot->schedule();
    // A trot: diagonal pairs share their phase.
    EXPECT_EQ(s[0].stance, s[3].stance);
    EXPECT_EQ(s[1].stance, s[2].stance);
    EXPECT_NE(s[0].stance, s[1].stance);
    for (int i = 0; i < 4; ++i) {
      if (!s[static_cast<size_t>(i)].stance) {
        ++swing_steps;
        // Swing feet are lifted above the stance height (except right at lift-off and touchdown).
        EXPECT_GE(trot->foot_targets_H()[static_cast<size_t>(i)].z(), trot->desired_foot_z_H() - 1e-12);
      }
    }
    obs.q = a.q_target;  // as if the joints tracked perfectly
    obs.time_s += 0.02;
  }
  EXPECT_GT(swing_steps, 80);
}

TEST_P(BuiltinPolicyTest, PerceptiveTrotDeclaresTheTerrainMapAndLandsOnTheTerrain) {
  const auto model = testing::LoadTestRobot(GetParam());
  if (!model) GTEST_SKIP() << GetParam().path << " is not there";
  auto blind = MakeBuiltinPolicy("trot", *model, nlohmann::json::object());
  const auto blind_terms = blind->required_terms();
  EXPECT_EQ(std::find(blind_terms.begin(), blind_terms.end(), ObsTerm::kTerrainMap), blind_terms.end());
  auto policy = MakeBuiltinPolicy(
      "trot", *model, nlohmann::json::parse(R"({"perceptive": true, "privileged": true, "stand_time_s": 0.0, "control_rate_hz": 200.0})"));
  const auto terms = policy->required_terms();
  EXPECT_NE(std::find(terms.begin(), terms.end(), ObsTerm::kTerrainMap), terms.end());
  auto* trot = dynamic_cast<TrotPolicy*>(policy.get());
  ASSERT_NE(trot, nullptr);

  // A single 0.10 m step up, its riser the cell from world x = 0.44 to 0.45, on 0.01 m cells.
  const terrains::Heightfield step = testing::MakeField(301, 101, 0.01, Eigen::Vector2d(-1.0, -0.5),
                                                        [](double x, double) { return x >= 0.45 - 1e-9 ? 0.1 : 0.0; });

  // The base walks at the command (true velocity given) with the joints tracking perfectly; each foot's target at its last swing step is
  // its touchdown. Feet of a diagonal pair land together: their touchdown heights differ by the terrain's heights
  // under their footholds, exactly, and no foothold is on or next to the riser.
  policy->Reset(1);
  Observation obs = StandingObservation(*model);
  obs.command = {0.3, 0.0, 0.0};
  obs.v_B = Eigen::Vector3d(0.3, 0.0, 0.0);  // privileged: the swing predicts its landing from the body's velocity
  const double dt = trot->control_dt_s(), base_z = model->config().nominal_base_height_m;
  Eigen::Vector3d p_WB(0.0, 0.0, base_z);
  std::array<bool, 4> was_swing{};
  std::array<Eigen::Vector3d, 4> last_swing_target;
  int pairs_across = 0;
  for (int k = 0; k < static_cast<int>(1.6 / dt); ++k) {
    obs.terrain = TerrainQuery(&step, p_WB, 0.0);
    const Action a = policy->Act(obs);
    std::vector<int> landed;
    for (int i = 0; i < 4; ++i) {
      const auto& f = trot->schedule()[static_cast<size_t>(i)];
      if (!f.stance) last_swing_target[static_cast<size_t>(i)] = trot->foot_targets_H()[static_cast<size_t>(i)];
      if (f.stance && was_swing[static_cast<size_t>(i)]) landed.push_back(i);
      was_swing[static_cast<size_t>(i)] = !f.stance;
    }
    if (landed.size() == 2) {
      const Eigen::Vector3d& a0 = last_swing_target[static_cast<size_t>(landed[0])];
      const Eigen::Vector3d& a1 = last_swing_target[static_cast<size_t>(landed[1])];
      // The terrain as the previous step saw it (the touchdown targets were planned then).
      const TerrainQuery then(&step, p_WB - Eigen::Vector3d(obs.command.vx_mps * dt, 0.0, 0.0), 0.0);
      const double h0 = then.SurfaceZ_H(a0.head<2>()) + base_z, h1 = then.SurfaceZ_H(a1.head<2>()) + base_z;
      EXPECT_NEAR(a0.z() - a1.z(), then.SurfaceZ_H(a0.head<2>()) - then.SurfaceZ_H(a1.head<2>()), 1e-9) << "step " << k;
      for (const double h : {h0, h1}) EXPECT_TRUE(std::abs(h) < 1e-9 || std::abs(h - 0.1) < 1e-9) << h;
      for (const Eigen::Vector3d* t : {&a0, &a1}) {
        const double x_W = p_WB.x() - obs.command.vx_mps * dt + t->x();
        EXPECT_TRUE(x_W <= 0.44 - 0.05 + 1e-9 || x_W >= 0.45 + 0.05 - 1e-9) << "foothold at x " << x_W;
      }
      if (std::abs(h0 - h1) > 0.05) ++pairs_across;
    }
    obs.q = a.q_target;
    obs.time_s += dt;
    p_WB.x() += obs.command.vx_mps * dt;
  }
  EXPECT_GT(pairs_across, 0) << "no diagonal pair landed with one foot on the step and one below";
}

// On a constant slope, standing: the stance targets of climb_height_per_slope_m k lie k·s higher (the base k·s lower
// when k < 0) than those of k = 0 going up (s > 0), and exactly where they were going down, where only
// descent_height_per_slope_m acts.
TEST_P(BuiltinPolicyTest, PerceptiveTrotChangesItsHeightOnClimbsByTheClimbGain) {
  const auto model = testing::LoadTestRobot(GetParam());
  if (!model) GTEST_SKIP() << GetParam().path << " is not there";
  const double k = -0.2;
  for (const double slope : {0.3, -0.3}) {
    const terrains::Heightfield plane =
        testing::MakeField(301, 301, 0.01, Eigen::Vector2d(-1.5, -1.5), [&](double x, double) { return slope * x; });
    std::array<std::array<Eigen::Vector3d, 4>, 2> targets;
    for (int with_gain = 0; with_gain < 2; ++with_gain) {
      nlohmann::json params = nlohmann::json::parse(
          R"({"perceptive": true, "privileged": true, "stand_time_s": 100.0, "control_rate_hz": 200.0,
              "perception": {"follow_footholds": true, "descent_height_per_slope_m": 0.1}})");
      params["perception"]["climb_height_per_slope_m"] = with_gain ? k : 0.0;
      TrotPolicy trot(*model, ParseTrotParams(params));
      trot.Reset(1);
      Observation obs = StandingObservation(*model);
      const Eigen::Vector3d p_WB(0.0, 0.0, model->config().nominal_base_height_m);
      for (int step = 0; step < 200; ++step) {  // 1 s: the slope's low-pass (0.1 s) has settled
        obs.terrain = TerrainQuery(&plane, p_WB, 0.0);
        (void)trot.Act(obs);
        obs.time_s += trot.control_dt_s();
      }
      targets[static_cast<size_t>(with_gain)] = trot.foot_targets_H();
    }
    const double expected_rise_m = slope > 0.0 ? -k * slope : 0.0;
    for (size_t i = 0; i < 4; ++i) {
      EXPECT_NEAR(targets[1][i].z() - targets[0][i].z(), expected_rise_m, 1e-4) << "slope " << slope << " foot " << i;
      EXPECT_NEAR((targets[1][i] - targets[0][i]).head<2>().norm(), 0.0, 1e-9) << "slope " << slope << " foot " << i;
    }
  }
}

// perception.stance_ratio is the perceptive mode's duty factor; the blind mode keeps its own.
TEST_P(BuiltinPolicyTest, PerceptiveTrotRunsItsOwnDutyFactor) {
  const auto model = testing::LoadTestRobot(GetParam());
  if (!model) GTEST_SKIP() << GetParam().path << " is not there";
  const terrains::Heightfield flat = FlatField();
  for (const bool perceptive : {false, true}) {
    nlohmann::json params = nlohmann::json::parse(
        R"({"privileged": true, "stand_time_s": 0.0, "control_rate_hz": 200.0, "frequency_hz": 2.0,
            "stance_ratio": 0.5, "perception": {"frequency_hz": 2.0, "stance_ratio": 0.6}})");
    params["perceptive"] = perceptive;
    TrotPolicy trot(*model, ParseTrotParams(params));
    trot.Reset(1);
    Observation obs = StandingObservation(*model);
    const Eigen::Vector3d p_WB(0.0, 0.0, model->config().nominal_base_height_m);
    const int steps = 400;  // two whole cycles at 2 Hz and 200 Hz
    std::array<int, 4> stance_steps{};
    for (int k = 0; k < steps; ++k) {
      if (perceptive) obs.terrain = TerrainQuery(&flat, p_WB, 0.0);
      (void)trot.Act(obs);
      for (size_t i = 0; i < 4; ++i) stance_steps[i] += trot.schedule()[i].stance ? 1 : 0;
      obs.time_s += trot.control_dt_s();
    }
    for (size_t i = 0; i < 4; ++i) {
      EXPECT_NEAR(static_cast<double>(stance_steps[i]) / steps, perceptive ? 0.6 : 0.5, 0.01)
          << (perceptive ? "perceptive" : "blind") << " foot " << i;
    }
  }
}

// perception.kd_velocity is the perceptive mode's body.kd_velocity: the same torques as setting body.kd_velocity there,
// other torques than without it when the base moves off its command, and no effect on the blind mode.
TEST_P(BuiltinPolicyTest, PerceptiveTrotDampsVelocityWithItsOwnGain) {
  const auto model = testing::LoadTestRobot(GetParam());
  if (!model) GTEST_SKIP() << GetParam().path << " is not there";
  const terrains::Heightfield flat = FlatField();
  auto first_torques = [&](bool perceptive, const std::string& gains) {
    nlohmann::json params = nlohmann::json::parse(R"({"privileged": true, "stand_time_s": 0.0})");
    params.merge_patch(nlohmann::json::parse(gains));
    params["perceptive"] = perceptive;
    TrotPolicy trot(*model, ParseTrotParams(params));
    trot.Reset(1);
    Observation obs = StandingObservation(*model);
    obs.v_B = Eigen::Vector3d(0.3, 0.0, 0.0);  // moving forward against a zero command
    const Eigen::Vector3d p_WB(0.0, 0.0, model->config().nominal_base_height_m);
    if (perceptive) obs.terrain = TerrainQuery(&flat, p_WB, 0.0);
    return Eigen::VectorXd(trot.Act(obs).tau_ff);
  };
  const Eigen::VectorXd own = first_torques(true, R"({"perception": {"kd_velocity": 90.0}})");
  EXPECT_TRUE(own.isApprox(first_torques(true, R"({"body": {"kd_velocity": 90.0}})"), 1e-12));
  EXPECT_GT((own - first_torques(true, "{}")).norm(), 0.1);
  EXPECT_TRUE(
      first_torques(false, R"({"perception": {"kd_velocity": 90.0}})").isApprox(first_torques(false, "{}"), 1e-12));
}

INSTANTIATE_TEST_SUITE_P(Robots, BuiltinPolicyTest, ::testing::ValuesIn(testing::CandidateRobots()),
                         [](const ::testing::TestParamInfo<testing::TestRobot>& info) { return info.param.label; });

}  // namespace
}  // namespace locobench::policies::builtin
