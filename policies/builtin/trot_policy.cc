#include "policies/builtin/trot_policy.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "policies/builtin/foot_placement.h"
#include "policies/builtin/stance_force.h"
#include "policies/builtin/swing_trajectory.h"

namespace locobench::policies::builtin {
namespace {

Gait ParseGait(const std::string& name) {
  if (name == "pace") return Gait::kPace;
  if (name == "bound") return Gait::kBound;
  if (name == "pronk") return Gait::kPronk;
  return Gait::kTrot;
}

double RampTowards(double current, double target, double max_step) {
  return current + std::clamp(target - current, -max_step, max_step);
}

// The command with its planar speed capped on a steep flight (PerceptionParams::climb_speed_mps, descent_speed_mps).
VelocityCommand CarefulOnFlights(VelocityCommand c, double slope_x, const PerceptionParams& p) {
  const double cap = slope_x > p.steep_slope ? p.climb_speed_mps : slope_x < -p.steep_slope ? p.descent_speed_mps : 0.0;
  const double speed = std::hypot(c.vx_mps, c.vy_mps);
  if (cap > 0.0 && speed > cap) {
    c.vx_mps *= cap / speed;
    c.vy_mps *= cap / speed;
  }
  return c;
}

}  // namespace

TrotPolicy::TrotPolicy(const robots::RobotModel& model, const TrotParams& params, double gravity_mps2)
    : robot_(model), params_(params), gravity_mps2_(gravity_mps2) {
  // The perceptive mode's own gait, trunk stiffness and damping and force split (perception.*; 0 keeps the blind
  // value).
  if (params_.perceptive) {
    const PerceptionParams& own = params_.perception;
    if (own.frequency_hz > 0.0) params_.frequency_hz = own.frequency_hz;
    if (own.stance_ratio > 0.0) params_.stance_ratio = own.stance_ratio;
    if (own.kp_attitude > 0.0) params_.body.kp_attitude = own.kp_attitude;
    if (own.kd_velocity > 0.0) params_.body.kd_velocity = own.kd_velocity;
    if (own.torque_limit_fraction > 0.0) params_.force.torque_limit_fraction = own.torque_limit_fraction;
  }
  // Stance shape from the default pose unless the tuning file sets it.
  const auto& p = robot_.default_p_BF_B();
  const double x_front = 0.5 * (p[0].x() + p[1].x()), x_rear = 0.5 * (p[2].x() + p[3].x());
  const double y_left = 0.5 * (p[0].y() + p[2].y()), y_right = 0.5 * (p[1].y() + p[3].y());
  stance_.length_m = params_.stance_length_m > 0.0 ? params_.stance_length_m : x_front - x_rear;
  stance_.width_m = params_.stance_width_m > 0.0 ? params_.stance_width_m : y_left - y_right;
  stance_.x_offset_m = 0.5 * (x_front + x_rear) + params_.stance_x_offset_m;
  body_height_m_ = params_.body_height_m > 0.0 ? params_.body_height_m : model.config().nominal_base_height_m;
  estimator_ = VelocityEstimator(params_.estimator);
  Reset(0);
}

std::vector<ObsTerm> TrotPolicy::required_terms() const {
  std::vector<ObsTerm> terms{ObsTerm::kBaseAngularVelocity, ObsTerm::kProjectedGravity, ObsTerm::kJointPositions,
                             ObsTerm::kJointVelocities, ObsTerm::kVelocityCommand};
  if (params_.use_gait_command) {
    terms.push_back(ObsTerm::kGaitClock);
    terms.push_back(ObsTerm::kGaitParameters);
  }
  if (params_.privileged) terms.push_back(ObsTerm::kBaseLinearVelocity);
  if (params_.perceptive) terms.push_back(ObsTerm::kTerrainMap);
  return terms;
}

std::array<Eigen::Vector2d, kNumFeet> TrotPolicy::SupportPoints_H(
    const Attitude& att, const std::array<Eigen::Vector3d, kNumFeet>& p_BF_B) const {
  std::array<Eigen::Vector2d, kNumFeet> points;
  for (size_t i = 0; i < kNumFeet; ++i) {
    const auto foothold = swings_[i].foothold_H();
    points[i] = !was_stance_[i] && foothold ? *foothold : Eigen::Vector2d((att.R_HB * p_BF_B[i]).head<2>());
  }
  return points;
}

double TrotPolicy::desired_foot_z_H() const { return -(body_height_m_ - robot_.foot_radius_m()); }

void TrotPolicy::Reset(std::uint64_t /*seed*/) {
  clock_.Reset(params_.stand_time_s, control_dt_s());
  estimator_.Reset();
  first_step_ = true;
  command_ = VelocityCommand{};
  v_H_.setZero();
  v_integral_.setZero();
  yaw_integral_ = 0.0;
  has_stood_.fill(false);
  ground_slope_.setZero();
  terrain_slope_.setZero();
  swings_.fill(PerceptiveSwing{});
  was_stance_.fill(true);
  for (int i = 0; i < kNumFeet; ++i) {
    const Eigen::Vector2d xy = NominalFootPosition(stance_, i);
    p_target_H_[static_cast<size_t>(i)] = Eigen::Vector3d(xy.x(), xy.y(), desired_foot_z_H());
    p_liftoff_H_[static_cast<size_t>(i)] = p_target_H_[static_cast<size_t>(i)];
  }
}

Action TrotPolicy::Act(const Observation& obs) {
  const robots::RobotModel& model = robot_.model();
  const int nq = model.nq();
  LOCO_DEMAND(obs.q.size() == nq && obs.qd.size() == nq, "observation q or q̇ has the wrong size");
  const double dt = control_dt_s();

  // Gait parameters: the controller's own, or the commanded ones.
  double frequency_hz = params_.frequency_hz;
  double stance_ratio = params_.stance_ratio;
  double swing_height_m = params_.swing_height_m;
  std::array<double, 3> offsets = GaitPhaseOffsets(ParseGait(params_.gait));
  double body_height_m = body_height_m_;
  if (params_.use_gait_command) {
    frequency_hz = obs.gait.frequency_hz;
    stance_ratio = obs.gait.stance_ratio;
    swing_height_m = obs.gait.swing_height_m;
    offsets = obs.gait.phase_offsets;
    if (obs.gait.body_height_m > 0.0) body_height_m = obs.gait.body_height_m;
  }

  // IMU and kinematics.
  const Attitude att = AttitudeFromGravity(obs.projected_gravity_B);
  const Eigen::Vector3d w_H = att.R_HB * obs.w_B;
  std::array<Eigen::Vector3d, kNumFeet> q_leg, p_BF_B, v_BF_B;
  std::array<Eigen::Matrix3d, kNumFeet> J;
  for (size_t i = 0; i < kNumFeet; ++i) {
    const int foot = static_cast<int>(i);
    q_leg[i] = robot_.LegAngles(obs.q, foot);
    p_BF_B[i] = LegForwardKinematics(robot_.leg(foot), q_leg[i]);
    J[i] = LegJacobian(robot_.leg(foot), q_leg[i]);
    v_BF_B[i] = J[i] * robot_.LegAngles(obs.qd, foot);
  }
  // Perceptive: the reference ground is a plane through the terrain under the stance rectangle (also the gaps'
  // reference) or, with follow_footholds, through the feet's support and planned footholds. The base keeps its height
  // above it at its own xy (ground_z0_H, measured, not filtered) and pitches with its low-passed slope.
  const PerceptionParams& perception = params_.perception;
  GroundPlane ground;
  double ground_z0_H = 0.0, pitch_des_rad = 0.0;
  if (params_.perceptive) {
    LOCO_DEMAND(obs.terrain.available(), "perceptive builtin:trot needs the terrain map in its observation");
    ground = FitGroundPlane(obs.terrain, Eigen::Vector2d(stance_.x_offset_m, 0.0),
                            stance_.length_m + 2.0 * perception.support_padding_m, stance_.width_m);
    Eigen::Vector2d slope = ground.slope;
    ground_z0_H = ground.ZAt(Eigen::Vector2d::Zero());
    if (perception.follow_footholds) {
      const GroundPlane support = FitSupportPlane(obs.terrain, SupportPoints_H(att, p_BF_B), robot_.foot_radius_m());
      slope = support.slope;
      ground_z0_H = support.ZAt(Eigen::Vector2d::Zero());
    }
    terrain_slope_ += (1.0 - std::exp(-dt / perception.slope_time_constant_s)) * (slope - terrain_slope_);
    pitch_des_rad = std::clamp(-perception.pitch_follow * std::atan(terrain_slope_.x()), -perception.max_pitch_rad,
                               perception.max_pitch_rad);
    body_height_m += perception.descent_height_per_slope_m * std::max(0.0, -terrain_slope_.x()) +
                     perception.climb_height_per_slope_m * std::max(0.0, terrain_slope_.x());
  }
  const double foot_z_H = -(body_height_m - robot_.foot_radius_m());
  if (first_step_) {
    clock_.Reset(params_.use_gait_command ? obs.gait.start_s : params_.stand_time_s, dt);
    // Start the foot targets where the feet are, at the stance height, so the first targets do not jump.
    for (size_t i = 0; i < kNumFeet; ++i) {
      const Eigen::Vector3d p_H = att.R_HB * p_BF_B[i];
      p_target_H_[i] = Eigen::Vector3d(p_H.x(), p_H.y(), foot_z_H);
    }
    first_step_ = false;
  }

  // Gait clock: all feet stand during the settling time (the commanded gait's start when it follows the command),
  // then the clock runs (policies/gait_clock.h's start rule).
  const std::array<FootSchedule, kNumFeet>& schedule = clock_.Step({frequency_hz, offsets, stance_ratio, params_.contact_sigma});
  const bool walking = clock_.running();
  std::array<double, kNumFeet> stance_weight{};
  for (size_t i = 0; i < kNumFeet; ++i) {
    stance_weight[i] = schedule[i].stance ? std::max(schedule[i].desired_contact, params_.force.min_weight) : 0.0;
  }

  // Velocity: leg odometry (or privileged truth), in H.
  if (params_.privileged) {
    v_H_ = att.R_HB * obs.v_B;
  } else {
    // Rolling feet: ω_calf × r·up, with ω_calf = ω_B + abduction rate about x_B + (hip + knee) rate about y_A.
    std::array<Eigen::Vector3d, kNumFeet> v_roll_B;
    const Eigen::Vector3d up_B = -obs.projected_gravity_B.normalized();
    for (size_t i = 0; i < kNumFeet; ++i) {
      const LegGeometry& leg = robot_.leg(static_cast<int>(i));
      const Eigen::Vector3d qd_leg = robot_.LegAngles(obs.qd, static_cast<int>(i));
      const double theta1 = leg.axis_sign[0] * q_leg[i][0];
      const Eigen::Vector3d y_A(0.0, std::cos(theta1), std::sin(theta1));
      const Eigen::Vector3d w_calf_B = obs.w_B + leg.axis_sign[0] * qd_leg[0] * Eigen::Vector3d::UnitX() +
                                       (leg.axis_sign[1] * qd_leg[1] + leg.axis_sign[2] * qd_leg[2]) * y_A;
      v_roll_B[i] = w_calf_B.cross(robot_.foot_radius_m() * up_B);
    }
    v_H_ = att.R_HB * estimator_.Update(p_BF_B, v_BF_B, obs.w_B, stance_weight, dt, &v_roll_B);
  }

  // Command ramp: bounded acceleration keeps step changes of the schedule from kicking the body.
  VelocityCommand c = obs.command;
  if (params_.perceptive) c = CarefulOnFlights(c, terrain_slope_.x(), perception);
  command_.vx_mps = RampTowards(command_.vx_mps, walking ? c.vx_mps : 0.0, params_.max_linear_accel_mps2 * dt);
  command_.vy_mps = RampTowards(command_.vy_mps, walking ? c.vy_mps : 0.0, params_.max_linear_accel_mps2 * dt);
  command_.yaw_rate_radps =
      RampTowards(command_.yaw_rate_radps, walking ? c.yaw_rate_radps : 0.0, params_.max_yaw_accel_radps2 * dt);
  const Eigen::Vector2d v_cmd(command_.vx_mps, command_.vy_mps);
  const Eigen::Vector2d v_err = v_H_.head<2>() - v_cmd;
  const double yaw_err = w_H.z() - command_.yaw_rate_radps;
  if (walking) {
    // Integrators bounded so that their share of the correction alone cannot exceed the bound (anti-windup).
    const double ki = params_.velocity_integral_gain, kiw = params_.yaw_rate_integral_gain;
    v_integral_ -= v_err * dt;
    if (ki > 0.0) v_integral_ = v_integral_.cwiseMax(-params_.max_velocity_correction_mps / ki)
                                    .cwiseMin(params_.max_velocity_correction_mps / ki);
    yaw_integral_ -= yaw_err * dt;
    if (kiw > 0.0) yaw_integral_ = std::clamp(yaw_integral_, -params_.max_yaw_rate_correction_radps / kiw,
                                              params_.max_yaw_rate_correction_radps / kiw);
  }
  const Eigen::Vector2d v_corr = (-params_.stance_velocity_gain * v_err + params_.velocity_integral_gain * v_integral_)
                                     .cwiseMax(-params_.max_velocity_correction_mps)
                                     .cwiseMin(params_.max_velocity_correction_mps);
  const double yaw_corr = std::clamp(-params_.yaw_rate_gain * yaw_err + params_.yaw_rate_integral_gain * yaw_integral_,
                                     -params_.max_yaw_rate_correction_radps, params_.max_yaw_rate_correction_radps);
  const Eigen::Vector2d v_stance = v_cmd + v_corr;
  const double yaw_stance = command_.yaw_rate_radps + yaw_corr;
  std::array<Eigen::Vector3d, kNumFeet> v_target_H;

  // Ground slope: where the feet stand (pressed down by the stance forces, so on the ground), once all four have stood.
  if (params_.estimate_ground_slope && walking && !params_.perceptive) {
    for (size_t i = 0; i < kNumFeet; ++i) {
      if (schedule[i].stance && schedule[i].progress > 0.2) {
        p_last_stance_H_[i] = att.R_HB * p_BF_B[i];
        has_stood_[i] = true;
      }
    }
    if (std::all_of(has_stood_.begin(), has_stood_.end(), [](bool b) { return b; })) {
      Eigen::Matrix<double, kNumFeet, 3> A;
      Eigen::Matrix<double, kNumFeet, 1> z;
      for (size_t i = 0; i < kNumFeet; ++i) {
        A.row(static_cast<int>(i)) << 1.0, p_last_stance_H_[i].x(), p_last_stance_H_[i].y();
        z[static_cast<int>(i)] = p_last_stance_H_[i].z();
      }
      const Eigen::Vector3d plane = A.colPivHouseholderQr().solve(z);
      const Eigen::Vector2d slope =
          plane.tail<2>().cwiseMax(-params_.max_ground_slope).cwiseMin(params_.max_ground_slope);
      ground_slope_ += (1.0 - std::exp(-dt / params_.ground_slope_time_constant_s)) * (slope - ground_slope_);
    }
  }
  // Blind: the stance height above the ground plane under foot position xy.
  auto ground_z = [&](const Eigen::Vector2d& xy) { return foot_z_H + ground_slope_.dot(xy); };
  // The attitude the joint targets assume: towards level (blind) or the terrain's pitch (perceptive).
  const Eigen::Quaterniond attitude_des =
      params_.perceptive ? Eigen::Quaterniond(Eigen::AngleAxisd(pitch_des_rad, Eigen::Vector3d::UnitY()))
                         : Eigen::Quaterniond::Identity();
  // Perceptive: the desired base rises along the plane as it moves; world-fixed points sink in H at that rate.
  const double ground_rise_mps = params_.perceptive ? terrain_slope_.dot(v_stance) : 0.0;
  SwingStep swing_step;
  if (params_.perceptive) {
    swing_step.terrain = &obs.terrain;
    swing_step.ground = ground;
    swing_step.foot_z_offset_m = foot_z_H - ground_z0_H;
    swing_step.foot_radius_m = robot_.foot_radius_m();
    swing_step.v_body = v_H_.head<2>();
    swing_step.yaw_rate_radps = w_H.z();
    swing_step.dt_s = dt;
    swing_step.swing_duration_s = (1.0 - stance_ratio) / frequency_hz;
  }

  // Foot targets in H.
  for (size_t i = 0; i < kNumFeet; ++i) {
    const int foot = static_cast<int>(i);
    Eigen::Vector3d& p = p_target_H_[i];
    if (schedule[i].stance) {
      // A standing foot stays put in the world while the body moves at the command: in H it moves at
      // −(v_cmd + ω_cmd ẑ × p). The joint PD on this moving target drives the body.
      const Eigen::Vector2d xy = p.head<2>();
      const Eigen::Vector2d v_foot = v_stance + yaw_stance * Eigen::Vector2d(-xy.y(), xy.x());
      p.head<2>() -= v_foot * dt;
      // Perceptive: on the terrain where the foot stands, for the base at its desired height. Where it stands, not
      // under its target, which can be on the other side of a riser when the foot landed off its foothold.
      if (params_.perceptive) {
        p.z() = SupportZ_H(obs.terrain, (att.R_HB * p_BF_B[i]).head<2>(), robot_.foot_radius_m()) +
                swing_step.foot_z_offset_m;
      } else {
        p.z() = ground_z(p.head<2>());
      }
      v_target_H[i] = Eigen::Vector3d(-v_foot.x(), -v_foot.y(), params_.perceptive ? -ground_rise_mps : 0.0);
    } else {
      if (was_stance_[i]) p_liftoff_H_[i] = p;
      // Touchdown: eq. (2)–(4) at φ = +0.5 with gain d (the neutral point), plus Raibert's velocity feedback, and the
      // motion of the body during the rest of this control step.
      const double gain = stance_ratio;
      Eigen::Vector2d xy_td =
          NominalFootPosition(stance_, foot) + RaibertOffset(stance_, foot, command_, frequency_hz, 0.5, gain);
      xy_td += (params_.velocity_feedback_s * v_err)
                   .cwiseMax(-params_.max_feedback_step_m)
                   .cwiseMin(params_.max_feedback_step_m);
      // Progress at the end of this control step: the target leads, as the PD holds it for the whole step.
      const double tau = std::min(1.0, schedule[i].progress + dt * frequency_hz / (1.0 - stance_ratio));
      if (params_.perceptive) {
        const Eigen::Vector2d p_foot_H = (att.R_HB * p_BF_B[i]).head<2>();
        if (was_stance_[i]) swings_[i].LiftOff(p_foot_H);
        const SwingTarget target = swings_[i].Step(swing_step, perception, xy_td, schedule[i].progress, tau, p_foot_H);
        p = target.p_H;
        v_target_H[i] = target.v_H;
      } else {
        const Eigen::Vector3d p_td(xy_td.x(), xy_td.y(), ground_z(xy_td));
        p = SwingPosition(p_liftoff_H_[i], p_td, swing_height_m, tau);
        v_target_H[i] =
            SwingVelocity(p_liftoff_H_[i], p_td, swing_height_m, tau) * frequency_hz / (1.0 - stance_ratio);
      }
    }
    was_stance_[i] = schedule[i].stance;
  }

  // Stance forces: weight, height, attitude and velocity PD, distributed over the stance feet.
  double height_sum = 0.0, height_weight = 0.0;
  for (size_t i = 0; i < kNumFeet; ++i) {
    if (!schedule[i].stance) continue;
    height_sum += stance_weight[i] * (-(att.R_HB * p_BF_B[i]).z() + robot_.foot_radius_m());
    height_weight += stance_weight[i];
  }
  double height_est = height_weight > 0.0 ? height_sum / height_weight : body_height_m;
  if (params_.perceptive) height_est = -ground_z0_H;  // the base above the reference ground, measured
  BodyPdInput pd;
  pd.mass_kg = robot_.mass_kg();
  pd.gravity_mps2 = gravity_mps2_;
  pd.height_error_m = body_height_m - height_est;
  pd.vz_mps = v_H_.z() - (params_.perceptive ? ground_rise_mps : 0.0);  // relative to the desired rise
  pd.roll_rad = att.roll_rad;
  pd.pitch_rad = att.pitch_rad - pitch_des_rad;
  pd.w_H = w_H;
  pd.v_xy_error_H = -v_err;
  pd.yaw_rate_error_radps = command_.yaw_rate_radps - w_H.z();
  const BodyWrench wrench = BodyPdWrench(params_.body, pd);
  const Eigen::Vector3d p_BC_B = robot_.CenterOfMass_B(obs.q);
  std::array<Eigen::Vector3d, kNumFeet> p_CF_H;
  for (size_t i = 0; i < kNumFeet; ++i) p_CF_H[i] = att.R_HB * (p_BF_B[i] - p_BC_B);
  // The torque-bounded split keeps each stance joint's force feed-forward within ± torque_limit_fraction of its
  // effort limit. (Bounding the whole joint torque, the PD's predicted share included, left the forces too little:
  // 1 of 10 at 180 mm against 8, with fraction 0.9.)
  const StanceForceParams& force = params_.force;
  const bool torque_bounded = force.torque_limit_fraction > 0.0;
  std::array<FootTorqueMap, kNumFeet> torque;
  if (torque_bounded) {
    for (size_t i = 0; i < kNumFeet; ++i) {
      torque[i].tau_per_force = -J[i].transpose() * att.R_HB.transpose();  // the feed-forward below
      for (size_t k = 0; k < 3; ++k) {
        torque[i].upper_nm[static_cast<int>(k)] =
            model.config().effort_limit[robot_.leg(static_cast<int>(i)).q_index[k]];
      }
      torque[i].lower_nm = -torque[i].upper_nm;
    }
  }
  const auto f_H = DistributeStanceForces(wrench, p_CF_H, stance_weight, force, torque_bounded ? &torque : nullptr);

  // Joint targets, gains and feed-forward.
  Action a;
  a.q_target = model.config().default_q;
  a.kp = Eigen::VectorXd::Constant(nq, params_.stance_kp);
  a.kd = Eigen::VectorXd::Constant(nq, params_.stance_kd);
  a.tau_ff = Eigen::VectorXd::Zero(nq);
  const Eigen::Matrix3d R_HB_target =
      Eigen::Quaterniond(att.R_HB).slerp(params_.attitude_target_blend, attitude_des).toRotationMatrix();
  for (size_t i = 0; i < kNumFeet; ++i) {
    const LegGeometry& leg = robot_.leg(static_cast<int>(i));
    const Eigen::Vector3d p_B = R_HB_target.transpose() * p_target_H_[i];
    const LegIkResult ik = SolveLegIkClamped(leg, p_B, params_.extension_ratio);
    Eigen::Vector3d tau = Eigen::Vector3d::Zero();
    if (params_.force_feed_forward) tau = -J[i].transpose() * (att.R_HB.transpose() * f_H[i]);
    Eigen::Vector3d qd_des = Eigen::Vector3d::Zero();
    if (params_.damping_feed_forward) {
      // Damped least squares: bounded joint rates near a stretched (singular) leg.
      const Eigen::Matrix3d& Ji = J[i];
      const Eigen::Vector3d v_B = att.R_HB.transpose() * v_target_H[i];
      qd_des = Ji.transpose() * (Ji * Ji.transpose() + 1e-4 * Eigen::Matrix3d::Identity()).ldlt().solve(v_B);
    }
    for (size_t k = 0; k < 3; ++k) {
      const int qi = leg.q_index[k];
      a.q_target[qi] = ik.q[static_cast<int>(k)];
      a.tau_ff[qi] = tau[static_cast<int>(k)];
      if (!schedule[i].stance) {
        a.kp[qi] = params_.swing_kp;
        a.kd[qi] = params_.swing_kd;
      }
      a.tau_ff[qi] += a.kd[qi] * qd_des[static_cast<int>(k)];
    }
  }
  a.raw = a.q_target - model.config().default_q;
  return a;
}

}  // namespace locobench::policies::builtin
