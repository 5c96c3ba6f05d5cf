// The flat-ground checks of builtin:trot, run through episodes::RunEpisode and scored with metrics/:
// both robots, random initial yaw and small pose noise, vx ∈ {0.3, 0.6, 1.0} m/s, vy 0.3 m/s, yaw rate 0.5 rad/s and a
// schedule changing every 5 s; no falls, mean ‖v_xy − c_xy‖ ≤ 0.10 m/s, mean |ω_z − c_ωz| ≤ 0.15 rad/s, the first
// second after the start and after each change excluded (EpisodeRecord::settle_window_s).
//
// CI runs a reduced matrix (2 seeds of 20 s; about 3 s of wall time at ~150× real time). The full matrix of the issue (10 seeds, 20 s) runs with
//   TROT_WALK_FULL=1 build/tests/policies/builtin/policies_builtin_trot_walk_test
// and prints the table recorded in docs/trot.md. TROT_WALK_SEEDS / TROT_WALK_SECONDS override either.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "episodes/episode.h"
#include "metrics/falls.h"
#include "metrics/tracking.h"
#include "policies/builtin/builtin_policy.h"
#include "robots/robot_loader.h"
#include "terrains/terrain_registry.h"

namespace locobench::episodes {
namespace {

struct Case {
  std::string label;
  std::vector<CommandSegment> commands;
};

std::vector<Case> Cases(double seconds) {
  auto constant = [](const std::string& label, double vx, double vy, double wz) {
    return Case{label, {CommandSegment{0.0, {vx, vy, wz}}}};
  };
  std::vector<Case> cases{constant("vx 0.3", 0.3, 0.0, 0.0), constant("vx 0.6", 0.6, 0.0, 0.0),
                          constant("vx 1.0", 1.0, 0.0, 0.0), constant("vy 0.3", 0.0, 0.3, 0.0),
                          constant("yaw 0.5", 0.0, 0.0, 0.5)};
  // Every 5 s a new command: forward, sideways, turning while walking, fast forward.
  const std::vector<VelocityCommand> schedule{{0.6, 0.0, 0.0}, {0.0, 0.3, 0.0}, {0.3, 0.0, -0.5},
                                                        {1.0, 0.0, 0.0}};
  Case changing{"schedule 5 s", {}};
  for (size_t k = 0; k < schedule.size() && 5.0 * static_cast<double>(k) < seconds; ++k) {
    changing.commands.push_back(CommandSegment{5.0 * static_cast<double>(k), schedule[k]});
  }
  cases.push_back(changing);
  return cases;
}

int EnvInt(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v != nullptr ? std::atoi(v) : fallback;
}
double EnvDouble(const char* name, double fallback) {
  const char* v = std::getenv(name);
  return v != nullptr ? std::atof(v) : fallback;
}

// The robot's tuning file, with TROT_WALK_PARAMS (a JSON object of trot fields) on top for tuning sessions.
nlohmann::json TunedParams(const std::string& robot) {
  nlohmann::json params = policies::builtin::LoadBuiltinParams(LOCOBENCH_SOURCE_DIR, robot);
  if (const char* env = std::getenv("TROT_WALK_PARAMS")) {
    const nlohmann::json over = nlohmann::json::parse(env);
    for (auto it = over.begin(); it != over.end(); ++it) params["trot"][it.key()] = it.value();
  }
  return params;
}

// One of the shipped robots (robots/NAME), without visual meshes or warnings.
robots::RobotModel LoadShippedRobot(const std::string& name) {
  robots::LoadOptions options;
  options.load_visual_meshes = false;
  options.warn = [](const std::string&) {};
  return robots::LoadRobot(std::string(LOCOBENCH_SOURCE_DIR) + "/robots/" + name, options);
}

struct CaseResult {
  int episodes = 0, falls = 0;
  double lin_sum = 0.0, lin_max = 0.0, yaw_sum = 0.0, yaw_max = 0.0;
  int scored = 0;
  std::string first_fall;
};

// A built-in policy runs at its control_rate_hz; a policy that declares no period runs at the default decimation.
TEST(ControlDecimationTest, BuiltinPoliciesRunAtTheirOwnRate) {
  const robots::RobotModel model = LoadShippedRobot("go1");
  const auto at_50 = policies::builtin::MakeBuiltinPolicy("trot", model, nlohmann::json::object());
  EXPECT_DOUBLE_EQ(at_50->control_dt_s(), 0.02);
  EXPECT_EQ(ControlDecimation(*at_50, 0.005, 7), 4);
  const auto at_200 = policies::builtin::MakeBuiltinPolicy("trot", model, {{"control_rate_hz", 200.0}});
  EXPECT_EQ(ControlDecimation(*at_200, 0.005, 4), 1);
  const auto stand = policies::builtin::MakeBuiltinPolicy("stand", model, {{"control_rate_hz", 100.0}});
  EXPECT_EQ(ControlDecimation(*stand, 0.005, 4), 2);
  struct Undeclared : policies::Policy {
    std::string name() const override { return "undeclared"; }
    std::vector<policies::ObsTerm> required_terms() const override { return {}; }
    void Reset(std::uint64_t) override {}
    policies::Action Act(const policies::Observation&) override { return {}; }
  } undeclared;
  EXPECT_EQ(ControlDecimation(undeclared, 0.005, 3), 3);
}

class TrotWalkTest : public ::testing::TestWithParam<std::string> {};

TEST_P(TrotWalkTest, FlatGroundTracking) {
  const robots::RobotModel model = LoadShippedRobot(GetParam());
  auto policy = policies::builtin::MakeBuiltinPolicy("trot", model, TunedParams(GetParam()));

  const bool full = std::getenv("TROT_WALK_FULL") != nullptr;
  const int seeds = EnvInt("TROT_WALK_SEEDS", full ? 10 : 2);
  const double seconds = EnvDouble("TROT_WALK_SECONDS", 20.0);

  std::cout << "builtin:trot on " << GetParam() << ", flat ground, " << seeds << " seeds × " << seconds
            << " s, random yaw, joint noise ±0.05 rad, spawn xy ±0.1 m\n";
  std::cout << "| case | falls | mean ‖v_xy − c_xy‖ [m/s] (worst seed) | mean |ω_z − c_ωz| [rad/s] (worst seed) |\n"
            << "|---|---|---|---|\n";
  double wall_s = 0.0, simulated_s = 0.0;
  for (const Case& c : Cases(seconds)) {
    CaseResult r;
    for (int seed = 0; seed < seeds; ++seed) {
      EpisodeSetup setup;
      setup.robot = &model;
      setup.length_s = seconds;
      setup.settle_window_s = 1.0;
      setup.commands = c.commands;
      setup.init.random_yaw = true;
      setup.init.joint_noise_rad = 0.05;
      setup.init.base_xy_noise_m = 0.1;
      setup.seed = 1000 + static_cast<std::uint64_t>(seed);
      const auto t0 = std::chrono::steady_clock::now();
      const metrics::EpisodeRecord record = RunEpisode(setup, *policy);
      wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      simulated_s += record.samples.empty() ? 0.0 : record.samples.back().state.time_s;
      ++r.episodes;
      if (record.termination != metrics::Termination::kNone) {
        ++r.falls;
        if (r.first_fall.empty()) {
          std::ostringstream why;
          why << "seed " << setup.seed << " at " << record.termination_time_s << " s: " << record.termination_detail;
          r.first_fall = why.str();
        }
      }
      const metrics::TrackingErrors e = metrics::ComputeTracking(record);
      if (e.lin_vel_error_mps.has_value() && e.yaw_rate_error_radps.has_value()) {
        r.lin_sum += *e.lin_vel_error_mps.value;
        r.yaw_sum += *e.yaw_rate_error_radps.value;
        r.lin_max = std::max(r.lin_max, *e.lin_vel_error_mps.value);
        r.yaw_max = std::max(r.yaw_max, *e.yaw_rate_error_radps.value);
        ++r.scored;
      }
    }
    const double lin = r.scored > 0 ? r.lin_sum / r.scored : NAN;
    const double yaw = r.scored > 0 ? r.yaw_sum / r.scored : NAN;
    std::cout << std::fixed << std::setprecision(3) << "| " << c.label << " | " << r.falls << "/" << r.episodes
              << " | " << lin << " (" << r.lin_max << ") | " << yaw << " (" << r.yaw_max << ") |"
              << (r.first_fall.empty() ? "" : "  first fall: " + r.first_fall) << "\n";
    EXPECT_EQ(r.falls, 0) << GetParam() << " " << c.label << ": " << r.first_fall;
    EXPECT_LE(lin, 0.10) << GetParam() << " " << c.label;
    EXPECT_LE(yaw, 0.15) << GetParam() << " " << c.label;
  }
  std::cout << std::setprecision(1) << "simulated " << simulated_s << " s in " << wall_s << " s of wall time ("
            << simulated_s / std::max(wall_s, 1e-9) << "× real time)\n";
}

// Rough terrain (random_uniform, d = 0.3) and pyramid slopes (d = 0.5, up and down) at vx = 0.5 m/s: no falls.
// A blind controller on these: slow enough for a default run, so it runs only with TROT_WALK_TERRAIN=1.
TEST_P(TrotWalkTest, RoughAndSlopesWithoutFalls) {
  if (std::getenv("TROT_WALK_TERRAIN") == nullptr) GTEST_SKIP() << "set TROT_WALK_TERRAIN=1 to run the terrain checks";
  const robots::RobotModel model = LoadShippedRobot(GetParam());
  auto policy = policies::builtin::MakeBuiltinPolicy("trot", model, TunedParams(GetParam()));
  const bool full = std::getenv("TROT_WALK_FULL") != nullptr;
  const int seeds = EnvInt("TROT_WALK_SEEDS", full ? 10 : 2);
  const double seconds = EnvDouble("TROT_WALK_SECONDS", 20.0);
  std::cout << "builtin:trot on " << GetParam() << ", vx 0.5 m/s, " << seeds << " seeds × " << seconds << " s\n"
            << "| terrain | falls | mean ‖v_xy − c_xy‖ [m/s] |\n|---|---|---|\n";
  const std::vector<std::pair<std::string, double>> terrains{
      {"random_uniform", 0.3}, {"pyramid_slope_up", 0.5}, {"pyramid_slope_down", 0.5}};
  for (const auto& [type, difficulty] : terrains) {
    int falls = 0, scored = 0;
    double lin = 0.0;
    std::string first_fall;
    for (int seed = 0; seed < seeds; ++seed) {
      terrains::TerrainSpec spec;
      spec.type = type;
      spec.difficulty = difficulty;
      // 20 s at 0.5 m/s is 10 m: a 24 m tile keeps the robot on the terrain (the default 8 m tile ends at 4 m).
      spec.length_m = 24.0;
      spec.width_m = 24.0;
      const terrains::Heightfield field = terrains::MakeTerrain(spec, 2000 + static_cast<std::uint64_t>(seed));
      EpisodeSetup setup;
      setup.robot = &model;
      setup.terrain = &field;
      setup.length_s = seconds;
      setup.commands = {CommandSegment{0.0, {0.5, 0.0, 0.0}}};
      setup.init.random_yaw = true;
      setup.init.joint_noise_rad = 0.05;
      setup.seed = 3000 + static_cast<std::uint64_t>(seed);
      const metrics::EpisodeRecord record = RunEpisode(setup, *policy);
      if (record.termination != metrics::Termination::kNone) {
        ++falls;
        if (first_fall.empty()) {
          std::ostringstream why;
          why << "seed " << setup.seed << " at " << record.termination_time_s << " s: " << record.termination_detail;
          first_fall = why.str();
        }
      }
      const metrics::TrackingErrors e = metrics::ComputeTracking(record);
      if (e.lin_vel_error_mps.has_value()) {
        lin += *e.lin_vel_error_mps.value;
        ++scored;
      }
    }
    std::cout << std::fixed << std::setprecision(3) << "| " << type << " d " << difficulty << " | " << falls << "/"
              << seeds << " | " << (scored > 0 ? lin / scored : NAN) << " |"
              << (first_fall.empty() ? "" : "  first fall: " + first_fall) << "\n";
    EXPECT_EQ(falls, 0) << GetParam() << " " << type << ": " << first_fall;
  }
}

// Stairs (stairs_straight: 8 risers, 0.31 m treads, starting 1 m ahead) at vx = 0.4 m/s facing +x: from 5 cm up in
// 5 mm steps, the highest step height climbed in 5 of 5 seeds. Climbed: no termination before the base passes the top
// riser by 0.5 m. Runs with TROT_WALK_STAIRS=1; prints the sweep; the figure is a baseline, not a pass/fail bound.
TEST_P(TrotWalkTest, StairsSweep) {
  if (std::getenv("TROT_WALK_STAIRS") == nullptr) GTEST_SKIP() << "set TROT_WALK_STAIRS=1 to run the stairs sweep";
  const robots::RobotModel model = LoadShippedRobot(GetParam());
  auto policy = policies::builtin::MakeBuiltinPolicy("trot", model, TunedParams(GetParam()));
  const int seeds = EnvInt("TROT_WALK_SEEDS", 5);
  const double start_m = 1.0, tread_m = 0.31, steps = 8.0;
  const double goal_x_m = start_m + steps * tread_m + 0.5;
  double best_m = 0.0;
  std::cout << "builtin:trot on " << GetParam() << ", stairs_straight at vx 0.4 m/s, " << seeds << " seeds\n";
  for (int mm = 50; mm <= 200; mm += 5) {
    terrains::TerrainSpec spec;
    spec.type = "stairs_straight";
    spec.params = {{"step_height_m", mm / 1000.0}};
    const terrains::Heightfield field = terrains::MakeTerrain(spec, 0);
    int climbed = 0;
    std::string why;
    for (int seed = 0; seed < seeds; ++seed) {
      EpisodeSetup setup;
      setup.robot = &model;
      setup.terrain = &field;
      setup.length_s = (goal_x_m + 0.5) / 0.4 + 2.0;
      setup.commands = {CommandSegment{0.0, {0.4, 0.0, 0.0}}};
      setup.init.random_yaw = false;
      setup.init.joint_noise_rad = 0.05;
      setup.seed = 4000 + static_cast<std::uint64_t>(seed);
      const metrics::EpisodeRecord record = RunEpisode(setup, *policy);
      double max_x = 0.0;
      for (const auto& sample : record.samples) max_x = std::max(max_x, sample.state.p_WB.x());
      if (max_x >= goal_x_m) {
        ++climbed;  // reached the landing; what happens after (the flight down) does not count here
      } else if (why.empty()) {
        std::ostringstream w;
        w << "seed " << setup.seed << ": reached x " << max_x << " m";
        if (record.termination != metrics::Termination::kNone) w << ", " << record.termination_detail;
        why = w.str();
      }
    }
    std::cout << "  step " << mm << " mm: " << climbed << "/" << seeds << (why.empty() ? "" : "  (" + why + ")") << "\n";
    if (climbed < seeds) break;
    best_m = mm / 1000.0;
  }
  std::cout << "highest step climbed in " << seeds << " of " << seeds << " seeds: " << best_m * 1000.0 << " mm\n";
}

// The perceptive mode (privileged terrain map) climbs a flight its robot fails blind, up and down in 24 s: 7 cm for Go1
// (blind: 0 of 5 from 70 mm), 13 cm for Ask1 (blind: 0 of 5 from 110 mm; exact stairs, docs/trot.md): one seed. Also
// the check that RunEpisode gives the mode its map (without it the policy throws and the episode ends in an error).
TEST_P(TrotWalkTest, PerceptiveClimbsAStairTheBlindModeCannot) {
  const robots::RobotModel model = LoadShippedRobot(GetParam());
  nlohmann::json params = TunedParams(GetParam());
  params["trot"]["perceptive"] = true;
  auto policy = policies::builtin::MakeBuiltinPolicy("trot", model, params);
  terrains::TerrainSpec spec;
  spec.type = "stairs_straight";
  spec.params = {{"step_height_m", GetParam() == "go1" ? 0.07 : 0.13}};
  const terrains::Heightfield field = terrains::MakeTerrain(spec, 0);
  const double goal_x_m = 1.0 + 7 * 0.31 + 0.5;  // 0.5 m past the top riser
  EpisodeSetup setup;
  setup.robot = &model;
  setup.terrain = &field;
  setup.length_s = 24.0;  // the far flight ends 7.96 m from the spawn: down it at the careful speed
  setup.commands = {CommandSegment{0.0, {0.4, 0.0, 0.0}}};
  setup.init.random_yaw = false;
  setup.init.joint_noise_rad = 0.03;
  setup.seed = 12;
  const metrics::EpisodeRecord record = RunEpisode(setup, *policy);
  double max_x = 0.0;
  for (const auto& sample : record.samples) max_x = std::max(max_x, sample.state.p_WB.x());
  EXPECT_GE(max_x, goal_x_m) << GetParam() << ": " << record.termination_detail;
  EXPECT_EQ(record.termination, metrics::Termination::kNone) << record.termination_detail;
}

INSTANTIATE_TEST_SUITE_P(Robots, TrotWalkTest, ::testing::Values("go1", "ask1"),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace locobench::episodes
