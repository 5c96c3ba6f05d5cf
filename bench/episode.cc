#include "bench/episode.h"

#include <algorithm>
#include <cmath>
#include <exception>

#include "metrics/base_frames.h"
#include "robots/kinematics.h"
#include "policies/builtin/gait_scheduler.h"
#include "terrains/heightfield.h"
#include "terrains/height_scan.h"
#include "terrains/random.h"

namespace locobench::bench {
namespace {

using metrics::Termination;
using policies::ObservationTerm;

double GroundHeight(const terrains::Heightfield* terrain, double x_m, double y_m) {
  return terrain ? terrain->HeightAt(x_m, y_m) : 0.0;
}

// Highest terrain point within `radius_m` of (x, y) (a 5 × 5 grid over the square), 0 on flat ground.
double HighestGroundNear(const terrains::Heightfield* terrain, double x_m, double y_m, double radius_m) {
  if (!terrain) return 0.0;
  double highest = terrain->HeightAt(x_m, y_m);
  for (int i = -2; i <= 2; ++i) {
    for (int j = -2; j <= 2; ++j) {
      highest = std::max(highest, terrain->HeightAt(x_m + 0.5 * i * radius_m, y_m + 0.5 * j * radius_m));
    }
  }
  return highest;
}

// Raises a spawn pose so that no foot starts lower above the terrain under it than it would on flat ground: on rough
// ground a foot spawned inside a bump is caught under the heightfield's surface (Bullet's sphere-triangle test flips
// the normal once the centre is below the triangle) and stays trapped for the whole episode. On flat ground, and
// wherever the terrain under every foot is no higher than under the base, the pose is unchanged.
void LiftSpawnAboveTerrain(const robots::RobotModel& model, const terrains::Heightfield* terrain,
                           sim::InitialState* initial) {
  if (!terrain) return;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.linear() = initial->R_WB.toRotationMatrix();
  X_WB.translation() = initial->p_WB;
  const std::vector<Eigen::Isometry3d> X_WL = robots::ComputeLinkPoses(model, X_WB, initial->q);
  const double ground_under_base_m = terrain->HeightAt(initial->p_WB.x(), initial->p_WB.y());
  double lift_m = 0.0;
  for (int foot = 0; foot < 4; ++foot) {
    const Eigen::Vector3d p_WF = robots::FramePose(model, X_WL, model.foot_frame(foot)).translation();
    const double highest_m = HighestGroundNear(terrain, p_WF.x(), p_WF.y(), 0.05);
    lift_m = std::max(lift_m, highest_m - ground_under_base_m);
  }
  initial->p_WB.z() += lift_m;
}

bool Needs(const std::vector<ObservationTerm>& terms, ObservationTerm term) {
  return std::find(terms.begin(), terms.end(), term) != terms.end();
}

// Model links whose ground contact ends the episode (robot.json names URDF links; merged ones map to their body).
std::vector<int> TerminalContactLinks(const robots::RobotModel& model) {
  std::vector<int> links;
  for (const std::string& name : model.config().termination.contact_links) {
    if (const auto frame = model.FindFrame(name)) links.push_back(model.frames()[static_cast<size_t>(*frame)].link);
  }
  return links;
}

policies::VelocityCommand CommandAt(const std::vector<CommandSegment>& commands, double t_s, int* segment) {
  *segment = 0;
  for (size_t i = 0; i < commands.size(); ++i) {
    if (commands[i].start_s <= t_s + 1e-9) *segment = static_cast<int>(i);
  }
  return commands.empty() ? policies::VelocityCommand{} : commands[static_cast<size_t>(*segment)].command;
}

policies::Observation Observe(const robots::RobotState& s, const std::vector<ObservationTerm>& terms,
                              const terrains::Heightfield* terrain) {
  policies::Observation obs;
  obs.time_s = s.time_s;
  obs.w_B = s.w_WB_B;
  obs.projected_gravity_B = s.projected_gravity_B();
  obs.R_WB_wxyz << s.R_WB.w(), s.R_WB.x(), s.R_WB.y(), s.R_WB.z();
  obs.q = s.q;
  obs.qd = s.qd;
  // Privileged terms are filled only for the policies that declare them.
  if (Needs(terms, ObservationTerm::kBaseLinearVelocity)) obs.v_B = s.v_WB_B;
  if (Needs(terms, ObservationTerm::kFootContacts)) {
    for (size_t foot = 0; foot < 4; ++foot) obs.foot_contacts[foot] = s.foot_normal_force_N[foot] > 0.0;
  }
  if (Needs(terms, ObservationTerm::kHeightScan)) {
    obs.height_scan.resize(terrains::kHeightScanPoints);
    const Eigen::Vector2d p_xy = s.p_WB.head<2>();
    if (terrain) {
      const auto heights = terrains::ScanHeights(*terrain, p_xy, metrics::YawOf(s.R_WB));
      for (int i = 0; i < terrains::kHeightScanPoints; ++i) {
        obs.height_scan[i] = s.p_WB.z() - heights[static_cast<size_t>(i)];
      }
    } else {
      obs.height_scan.setConstant(s.p_WB.z());
    }
  }
  return obs;
}

// Checks robot.json's termination rules and finiteness; returns kNone while the episode goes on.
Termination CheckTermination(const robots::RobotModel& model, const std::vector<int>& terminal_links,
                             const robots::RobotState& s, const terrains::Heightfield* terrain, std::string* detail) {
  if (!s.IsFinite()) {
    *detail = "the simulation state became non-finite";
    return Termination::kDiverged;
  }
  for (int link : s.links_in_ground_contact) {
    if (std::find(terminal_links.begin(), terminal_links.end(), link) != terminal_links.end()) {
      *detail = model.links()[static_cast<size_t>(link)].name + " touched the ground";
      return Termination::kContact;
    }
  }
  const auto& rules = model.config().termination;
  if (s.tilt_rad() > rules.max_tilt_rad) {
    *detail = "tilt " + std::to_string(s.tilt_rad()) + " rad over the limit";
    return Termination::kTilt;
  }
  const double height_m = s.p_WB.z() - GroundHeight(terrain, s.p_WB.x(), s.p_WB.y());
  if (height_m < rules.min_base_height_m) {
    *detail = "base " + std::to_string(height_m) + " m above the ground, under the limit";
    return Termination::kBaseHeight;
  }
  return Termination::kNone;
}

bool ActionIsUsable(const policies::Action& a, int nq, std::string* detail) {
  if (a.q_target.size() != nq || a.kp.size() != nq || a.kd.size() != nq || a.tau_ff.size() != nq) {
    *detail = "the policy's action has the wrong size";
    return false;
  }
  if (!a.q_target.allFinite() || !a.kp.allFinite() || !a.kd.allFinite() || !a.tau_ff.allFinite()) {
    *detail = "the policy's action is not finite";
    return false;
  }
  return true;
}

}  // namespace

int ControlDecimation(const policies::Policy& policy, double physics_dt_s, int default_decimation) {
  const double control_dt_s = policy.control_dt_s();
  if (!(control_dt_s > 0.0)) return default_decimation;
  return std::max(1, static_cast<int>(std::lround(control_dt_s / physics_dt_s)));
}

metrics::EpisodeRecord RunEpisode(const EpisodeSetup& setup) {
  const robots::RobotModel& model = *setup.robot;
  const robots::RobotConfig& config = model.config();
  policies::Policy& policy = *setup.policy;
  const double control_dt_s = setup.world.dt_s * setup.decimation;

  metrics::EpisodeRecord record;
  record.robot = model.name();
  record.control_dt_s = control_dt_s;
  record.episode_length_s = setup.length_s;
  record.total_mass_kg = model.total_mass_kg();
  record.settle_window_s = setup.settle_window_s;
  record.nominal_base_height_m = config.nominal_base_height_m;
  record.effort_limit = config.effort_limit;
  for (const auto& joint : model.joints()) record.joint_names.push_back(joint.name);
  record.joint_lower.resize(model.nq());
  record.joint_upper.resize(model.nq());
  for (const auto& joint : model.joints()) {
    record.joint_lower[joint.q_index] = joint.lower;
    record.joint_upper[joint.q_index] = joint.upper;
  }
  for (size_t i = 1; i < setup.commands.size(); ++i) record.command_change_times_s.push_back(setup.commands[i].start_s);

  // One generator per episode, from its seed: the initial state does not depend on anything else.
  terrains::Rng rng(terrains::MixSeed(setup.seed, terrains::HashName("episode.initial_state")));
  sim::InitialState initial;
  const double yaw_rad = setup.init.random_yaw ? rng.Uniform(-M_PI, M_PI) : 0.0;
  initial.R_WB = Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
  const double x_m = setup.spawn_xy_m.x() + rng.Uniform(-1.0, 1.0) * setup.init.base_xy_noise_m;
  const double y_m = setup.spawn_xy_m.y() + rng.Uniform(-1.0, 1.0) * setup.init.base_xy_noise_m;
  initial.p_WB = Eigen::Vector3d(x_m, y_m, GroundHeight(setup.terrain, x_m, y_m) + config.spawn_base_height_m);
  initial.q = config.default_q;
  record.start_xy_m = Eigen::Vector2d(x_m, y_m);
  record.goal_yaw_rad = setup.goal_yaw_rad;
  record.goal_distance_m = setup.goal_distance_m;
  for (int i = 0; i < model.nq(); ++i) initial.q[i] += rng.Uniform(-1.0, 1.0) * setup.init.joint_noise_rad;
  LiftSpawnAboveTerrain(model, setup.terrain, &initial);

  const std::vector<ObservationTerm> terms = policy.required_terms();
  const std::vector<int> terminal_links = TerminalContactLinks(model);
  const bool follows_gait = Needs(terms, ObservationTerm::kGaitCommand);
  policies::builtin::GaitScheduler gait_clock;
  Eigen::VectorXd last_action;

  const int control_steps = static_cast<int>(std::lround(setup.length_s / control_dt_s));
  const int push_every = setup.perturbations.push_interval_s > 0.0
                             ? std::max(1, static_cast<int>(std::lround(setup.perturbations.push_interval_s / control_dt_s)))
                             : 0;
  record.samples.reserve(static_cast<size_t>(control_steps));
  try {
    sim::World world(model, setup.terrain, setup.world);
    world.Reset(initial);
    policy.Reset(terrains::MixSeed(setup.seed, terrains::HashName("episode.policy")));
    for (int step = 0; step < control_steps; ++step) {
      metrics::EpisodeSample sample;
      policies::Observation obs = Observe(world.state(), terms, setup.terrain);
      obs.command = CommandAt(setup.commands, obs.time_s, &sample.command_segment);
      obs.gait = setup.gait;
      obs.last_action = last_action;
      if (follows_gait) {
        const auto feet = gait_clock.Evaluate(setup.gait.phase_offsets, setup.gait.stance_ratio);
        for (size_t foot = 0; foot < 4; ++foot) sample.desired_contact[foot] = feet[foot].desired_contact;
        gait_clock.Advance(control_dt_s, setup.gait.frequency_hz);
      }
      const policies::Action action = policy.Act(obs);
      if (!ActionIsUsable(action, model.nq(), &record.termination_detail)) {
        record.termination = Termination::kDiverged;
        record.termination_time_s = world.state().time_s;
        break;
      }
      if (push_every > 0 && step > 0 && step % push_every == 0) {
        const double v_max = setup.perturbations.push_max_velocity_mps;
        const robots::RobotState& before = world.state();
        // Two statements: the order of the draws must not depend on the compiler's argument evaluation order.
        const double vx_mps = rng.Uniform(-v_max, v_max);
        const double vy_mps = rng.Uniform(-v_max, v_max);
        world.SetBaseVelocity(Eigen::Vector3d(vx_mps, vy_mps, before.v_WB_W.z()), before.w_WB_W);
      }
      // Scaled once per control step, not per physics step (three vector temporaries each).
      const double strength = setup.perturbations.motor_strength;
      const Eigen::VectorXd kp = strength * action.kp, kd = strength * action.kd, tau_ff = strength * action.tau_ff;
      for (int substep = 0; substep < setup.decimation; ++substep) world.StepPd(action.q_target, kp, kd, tau_ff);
      last_action = action.raw;
      const robots::RobotState& s = world.state();
      sample.state = s;
      sample.command = {obs.command.vx_mps, obs.command.vy_mps, obs.command.yaw_rate_radps};
      sample.action = action.raw;
      sample.q_target = action.q_target;
      for (size_t foot = 0; foot < 4; ++foot) {
        sample.terrain_height_under_foot_m[foot] = GroundHeight(setup.terrain, s.p_WF[foot].x(), s.p_WF[foot].y());
      }
      sample.terrain_height_under_base_m = GroundHeight(setup.terrain, s.p_WB.x(), s.p_WB.y());
      record.samples.push_back(std::move(sample));
      const Termination termination = CheckTermination(model, terminal_links, s, setup.terrain,
                                                       &record.termination_detail);
      if (termination != Termination::kNone) {
        record.termination = termination;
        record.termination_time_s = s.time_s;
        break;
      }
    }
  } catch (const std::exception& error) {
    record.termination = Termination::kError;
    record.termination_detail = error.what();
    record.termination_time_s = record.samples.empty() ? 0.0 : record.samples.back().state.time_s;
  }
  return record;
}

}  // namespace locobench::bench
