// What one episode is, before it runs: the robot, the ground, the commands, the randomisation ranges and the seed that
// draws everything random about it. Evaluation (bench/ expands suites into these) and training build the same struct,
// so a policy is trained and judged under the same rules.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "common/velocity_command.h"
#include "policies/policy.h"
#include "robots/robot_model.h"
#include "sim/world.h"

namespace locobench::terrains {
class Heightfield;
}

namespace locobench::episodes {

struct InitialRandomisation {
  bool random_yaw = true;        // initial yaw uniform in [-π, π)
  double joint_noise_rad = 0.0;  // uniform ± on every joint of the default pose
  double base_xy_noise_m = 0.0;  // uniform ± on the spawn position
};

// Dynamics randomisation ranges (legged_gym's domain randomisation); each episode draws its values from its seed.
struct Randomisation {
  double friction_min = 1.0;  // ground friction coefficient
  double friction_max = 1.0;
  double added_base_mass_min_kg = 0.0;
  double added_base_mass_max_kg = 0.0;
  double motor_strength_min = 1.0;  // factor on every commanded torque (PD and feed-forward)
  double motor_strength_max = 1.0;
  double push_interval_s = 0.0;        // 0: no pushes
  double push_max_velocity_mps = 0.0;  // each push sets the base xy velocity to U(±max) per axis
  bool observation_noise = false;      // neural policies add their spec's noise when true
};

// The values one episode drew from Randomisation.
struct Perturbations {
  double friction = 1.0;
  double added_base_mass_kg = 0.0;
  double motor_strength = 1.0;
};

struct EpisodeSetup {
  const robots::RobotModel* robot = nullptr;
  const terrains::Heightfield* terrain = nullptr;  // nullptr: flat ground (Bullet's plane)
  Eigen::Vector2d spawn_xy_m = Eigen::Vector2d::Zero();
  sim::WorldConfig world;  // friction and added mass are overwritten by the episode's draws
  // Physics steps per control step for a policy that declares no control period (Policy::control_dt_s); a policy that
  // declares one runs at it (ControlDecimation).
  int fallback_decimation = 4;
  double length_s = 20.0;
  double settle_window_s = 1.0;
  std::vector<CommandSegment> commands;  // sorted by start_s; the first starts at 0
  policies::GaitCommand gait;
  InitialRandomisation init;
  Randomisation randomisation;
  std::optional<double> goal_yaw_rad;  // directional tiles (terrains::ResolvedTerrain), recorded for success
  double goal_distance_m = 0.0;
  std::uint64_t seed = 0;      // seeds the episode's generators and the policy
  bool record_samples = true;  // false: keep no per-step samples (training reads the state as it goes)
  // Also record EpisodeSample::sole_ground_height_m (33 terrain look-ups per foot and step), which only traces and
  // their foot plots read: the runner asks for it for the episodes that keep a trace.
  bool record_sole_ground = false;
  // Check the gains of the first control step (times the episode's motor strength) against the explicit PD's
  // stability limit (sim/pd_stability.h) and record the ratio: an episode past it diverges for the robot's sake, not
  // the policy's. One extra World is built for it, so training leaves it off.
  bool check_pd_stability = false;
};

}  // namespace locobench::episodes
