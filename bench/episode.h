// One episode: a robot in a World over a terrain, driven by a Policy at the control rate with PD at the physics rate,
// recorded into an EpisodeRecord. This is the loop of design.md "One episode, as data".
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "metrics/episode_record.h"
#include "policies/policy.h"
#include "robots/robot_model.h"
#include "sim/world.h"

namespace locobench::terrains {
class Heightfield;
}

namespace locobench::bench {

struct CommandSegment {
  double start_s = 0.0;
  policies::VelocityCommand command;
};

struct InitialRandomisation {
  bool random_yaw = true;            // initial yaw uniform in [-π, π)
  double joint_noise_rad = 0.0;      // uniform ± on every joint of the default pose
  double base_xy_noise_m = 0.0;      // uniform ± on the spawn position
};

// Per-episode perturbations (values already drawn; the suite's ranges are in bench/suite.h).
struct Perturbations {
  double motor_strength = 1.0;         // factor on every commanded torque (PD and feed-forward)
  double push_interval_s = 0.0;        // 0: no pushes
  double push_max_velocity_mps = 0.0;  // each push sets the base xy velocity to U(±max) per axis
};

struct EpisodeSetup {
  const robots::RobotModel* robot = nullptr;
  const terrains::Heightfield* terrain = nullptr;  // nullptr: flat ground
  Eigen::Vector2d spawn_xy_m = Eigen::Vector2d::Zero();
  policies::Policy* policy = nullptr;              // Reset(seed) is called by RunEpisode
  sim::WorldConfig world;
  int decimation = 4;                              // physics steps per control step
  double length_s = 20.0;
  double settle_window_s = 1.0;
  std::vector<CommandSegment> commands;            // sorted by start_s; the first starts at 0
  policies::GaitCommand gait;
  InitialRandomisation init;
  Perturbations perturbations;
  std::optional<double> goal_yaw_rad;  // directional tiles (terrains::ResolvedTerrain), recorded for success
  double goal_distance_m = 0.0;
  std::uint64_t seed = 0;                          // seeds the episode generator and the policy
};

// Physics steps per control step for `policy`: its own control period (Policy::control_dt_s, rounded to a whole number
// of physics steps, at least 1) when it declares one, else `default_decimation` (the suite's physics.decimation).
int ControlDecimation(const policies::Policy& policy, double physics_dt_s, int default_decimation);

// Runs to the end or to the first termination (robot.json rules, non-finite state, policy exception).
// Never throws for simulation or policy failures: they become the record's termination.
metrics::EpisodeRecord RunEpisode(const EpisodeSetup& setup);

}  // namespace locobench::bench
