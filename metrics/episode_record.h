// EpisodeRecord: everything metrics need from one episode, recorded at the control rate by the episode loop
// (episodes/). Metrics are pure functions of it (metrics/*.h); it holds no Bullet and no policy types.
#pragma once

#include <Eigen/Core>
#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "common/gravity.h"
#include "common/velocity_command.h"
#include "robots/robot_state.h"

namespace locobench::metrics {

struct EpisodeSample {
  robots::RobotState state;        // after the control step's physics substeps
  VelocityCommand command;         // the command in force during this step (yaw-aligned base frame)
  int command_segment = 0;         // index of the command schedule segment
  Eigen::VectorXd action;          // the policy's raw output (empty if none)
  Eigen::VectorXd q_target;        // joint targets sent to the PD [rad]
  std::array<double, 4> terrain_height_under_foot_m{0.0, 0.0, 0.0, 0.0};  // terrain z under each foot (x, y)
  // Lowest z of the foot sphere's bottom where it rests on the terrain at its (x, y): the terrain under the sole,
  // which stays on a tread's edge while the sphere's centre is past it (terrain_height_under_foot_m drops there).
  // Equals terrain_height_under_foot_m on level ground and for feet without a sphere. Recorded only when
  // EpisodeSetup::record_sole_ground (the runner's traced episodes); 0 otherwise.
  std::array<double, 4> sole_ground_height_m{0.0, 0.0, 0.0, 0.0};
  double terrain_height_under_base_m = 0.0;
  // Commanded contact probability per foot (WTW C(t)) when the policy follows a gait clock; NaN otherwise.
  std::array<double, 4> desired_contact{std::numeric_limits<double>::quiet_NaN(),
                                        std::numeric_limits<double>::quiet_NaN(),
                                        std::numeric_limits<double>::quiet_NaN(),
                                        std::numeric_limits<double>::quiet_NaN()};
};

// kLeftTerrain: the base or a foot went past the edge of a bounded terrain tile: the harness ran out of ground, the
// robot did not fall (not charged as a fall, not scored for success).
enum class Termination { kNone, kContact, kTilt, kBaseHeight, kLeftTerrain, kDiverged, kError };

struct EpisodeRecord {
  std::string robot;
  double control_dt_s = 0.02;
  double episode_length_s = 20.0;         // requested length
  double total_mass_kg = 0.0;
  double gravity_mps2 = kDefaultGravity_mps2;  // the world's [m/s²]
  double settle_window_s = 1.0;           // excluded after the start and after each command change
  double nominal_base_height_m = 0.0;
  std::array<double, 4> foot_radius_m{0.0, 0.0, 0.0, 0.0};  // foot spheres (robots/foot_sphere.h); 0: none [m]
  Eigen::VectorXd effort_limit;           // [N m] (nq)
  Eigen::VectorXd joint_lower;            // [rad] (nq)
  Eigen::VectorXd joint_upper;            // [rad] (nq)
  std::vector<std::string> joint_names;   // (nq) in q order; optional, names the joint columns of trace CSVs
  std::vector<double> command_change_times_s;  // start times of command segments after the first
  Eigen::Vector2d start_xy_m = Eigen::Vector2d::Zero();  // base position at the start [m]
  // Directional tiles (a straight staircase): success means getting goal_distance_m along heading goal_yaw_rad.
  std::optional<double> goal_yaw_rad;
  double goal_distance_m = 0.0;
  std::vector<EpisodeSample> samples;     // one per control step
  Termination termination = Termination::kNone;
  double termination_time_s = std::numeric_limits<double>::quiet_NaN();
  std::string termination_detail;         // e.g. "FL_thigh touched the ground", the error message
  // (kp h² + 2 kd h) / (4 I) of the first control step's gains at the physics step h (sim/pd_stability.h): stable
  // below 1; NaN when not checked (EpisodeSetup::check_pd_stability).
  double pd_stability_ratio = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace locobench::metrics
