// Parameters of builtin:trot and builtin:stand as plain structs with defaults (configuration is data): every field
// can be set from JSON under the same name, nested objects for the sub-structs. Per-robot tuning lives in
// policies/builtin/params/<robot>.json ({"stand": {...}, "trot": {...}}); unknown keys are errors, so a typo in a tuning
// file does not silently fall back to a default.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>

#include "policies/builtin/stance_force.h"
#include "policies/builtin/swing_trajectory.h"
#include "policies/builtin/terrain_perception.h"
#include "policies/builtin/velocity_estimator.h"

namespace locobench::policies::builtin {

// The perceptive mode's tuning (TrotParams::perceptive; docs/trot.md "Perceptive mode"). Read only when it is on.
struct PerceptionParams {
  // The perceptive mode's own gait frequency [Hz] and roll/pitch stiffness [N·m/rad] (0: the blind mode's
  // frequency_hz and body.kp_attitude): a robot may need a quicker step and a stiffer trunk on a flight.
  double frequency_hz = 0.0;
  double kp_attitude = 0.0;
  // The mode's horizontal velocity damping, body.kd_velocity [N·s/m] (0: the blind mode's): going down a flight the
  // base surges on each step down (Ask1: 0.5–0.65 m/s against 0.2), and its front thighs then touch the step noses.
  double kd_velocity = 0.0;
  // The mode's duty factor (0: the blind mode's): with longer stance phases the legs overlap, so the base is on more
  // than two feet while a front foot steps down a riser.
  double stance_ratio = 0.0;
  // The perceptive mode's force.torque_limit_fraction (0: the blind mode's): climbing high risers loads the rear
  // knees to their effort limit, where the torque-bounded force split hands load to the front feet.
  double torque_limit_fraction = 0.0;
  FootholdSearchParams foothold;
  // The touchdown foothold is searched again each step until this swing progress; a foothold chosen before is kept
  // while it stays clear and no more than foothold_hysteresis_m further from the target than the best new one.
  double foothold_freeze_progress = 0.6;
  double foothold_hysteresis_m = 0.03;
  // Swing apex: the foot sphere's bottom clearance_m above the highest terrain along its path, and its centre at least
  // min_lift_m above the higher of lift-off and touchdown.
  double clearance_m = 0.04;
  double min_lift_m = 0.06;
  LiftFirstTiming swing;
  // The swing target stays at least this far above the terrain under where the foot is (measured; SupportZ_H of the
  // foot sphere) [m]; 0: no floor. A foot that lags behind its trajectory on a step down is then not lowered onto the
  // nose it has not yet passed (Go1 and Ask1 landed there, 1.7 cm short of the edge, and fell), and every swing ends
  // this far above its foothold, the stance target then pressing the foot down.
  double swing_floor_m = 0.0;
  // Reference ground: a plane through the terrain under the stance rectangle, lengthened by support_padding_m at
  // each end; the base keeps body_height_m above it and pitches by pitch_follow × its slope angle (bounded).
  double support_padding_m = 0.15;
  // Body height and pitch from the plane through the four feet's support (stance feet where they stand, swing feet
  // at their planned footholds) instead of the terrain under the stance rectangle: the body lowers and pitches while
  // a front foot swings down a step, before it lands, and a leg need not reach further than it can.
  bool follow_footholds = false;
  double pitch_follow = 1.0;
  double max_pitch_rad = 0.6;
  double slope_time_constant_s = 0.1;  // low-pass of the plane's slope (its height is not filtered: a measurement)
  // Going down, the base rises by this times the plane's downward slope: a knee-backward leg's knee trails behind
  // and below its hip, over the step behind the foot, and only a longer leg keeps it above that step's nose.
  double descent_height_per_slope_m = 0.0;
  // Going up, the base rises (negative: lowers) by this times the plane's upward slope. Lowered, Go1 climbs 30–40 mm
  // higher risers (docs/trot.md): the stalls on a flight end by tilt, and a lower centre of mass tips later.
  double climb_height_per_slope_m = 0.0;
  // Careful on flights: where the plane under the support polygon rises (falls) along the heading by more than
  // steep_slope, the planar command is capped at climb_speed_mps (descent_speed_mps) [m/s]; 0: no cap.
  double steep_slope = 0.25;
  double climb_speed_mps = 0.0;
  double descent_speed_mps = 0.0;
};

struct TrotParams {
  // Gait (walk-these-ways parameters).
  std::string gait = "trot";      // trot, pace, bound, pronk
  double frequency_hz = 2.0;      // f [Hz]
  double stance_ratio = 0.5;      // d: duty factor
  double swing_height_m = 0.08;   // peak foot clearance above the lift-off/touchdown line [m]
  double contact_sigma = 0.07;    // σ of the desired-contact smoothing
  bool use_gait_command = false;  // take f, offsets, d, swing and body height from Observation::gait instead
  double stand_time_s = 0.5;      // all feet in stance at the start of an episode, to settle [s]
  double control_rate_hz = 50.0;  // the policy's control rate; the episode engine runs it at this rate (whole physics steps)

  // Stance shape and height (0: derived from the model's default pose and nominal base height).
  double stance_width_m = 0.0;    // W [m]
  double stance_length_m = 0.0;   // L [m]
  double stance_x_offset_m = 0.0; // added to the default-pose stance centre [m]
  double body_height_m = 0.0;     // base origin above the ground [m]
  // Ground slope from the stance feet (a plane z = a + b x + c y in H fitted to where each foot last stood, low-passed):
  // foot targets follow the plane, so a blind robot on a slope does not reach for ground that is not there.
  bool estimate_ground_slope = true;
  double ground_slope_time_constant_s = 0.3;
  double max_ground_slope = 0.5;  // |b|, |c| bound [-]

  // Foot placement: touchdown = p_norm + Raibert offset (φ = +0.5, gain d) + k_v·(v − v_cmd).
  double velocity_feedback_s = 0.05;  // k_v [s]
  double max_feedback_step_m = 0.10;  // bound on the feedback term [m]

  // Stance feet move at −(v_cmd + v_corr + ω ẑ × p) in H, with v_corr = k_p (v_cmd − v) + k_i ∫(v_cmd − v) dt
  // (bounded): the proportional and integral velocity feedback that the joint PD turns into traction.
  double stance_velocity_gain = 0.0;       // k_p [-]
  double velocity_integral_gain = 0.0;     // k_i [1/s]
  double max_velocity_correction_mps = 0.3;
  double yaw_rate_gain = 0.0;              // the same k_p for yaw: ω_stance = ω_cmd + k (ω_cmd − ω)
  double yaw_rate_integral_gain = 0.0;     // [1/s]
  double max_yaw_rate_correction_radps = 0.5;

  // Command ramp: the controller's internal command follows the commanded one at bounded acceleration.
  double max_linear_accel_mps2 = 2.0;
  double max_yaw_accel_radps2 = 4.0;

  // Joint PD gains chosen by the controller, per leg phase [N m/rad], [N m s/rad].
  double stance_kp = 20.0;
  double stance_kd = 0.6;
  double swing_kp = 30.0;
  double swing_kd = 0.8;
  bool force_feed_forward = true;  // add −Jᵀ f of the stance forces
  // Add kd·q̇_des (q̇_des = J⁻¹ v_foot,des): the PD's damping acts on the velocity error instead of braking the motion
  // it is asked to make (a stance leg sweeping back at 1 m/s turns at ~5 rad/s: 3 N m of braking at kd 0.6).
  bool damping_feed_forward = true;
  double extension_ratio = 0.97;   // IK keeps the leg below this fraction of full extension
  // Foot targets (in H) are mapped into B with the attitude slerp(R_HB, level, attitude_target_blend): 0 uses the
  // measured roll and pitch (the feet go where H says, whatever the body does), 1 assumes the body is level, so that a
  // tilt of the body moves the joints away from their targets and the joint PD, at the physics rate, pushes it back.
  double attitude_target_blend = 0.0;

  BodyPdGains body;
  StanceForceParams force;
  VelocityEstimatorParams estimator;
  bool privileged = false;  // use the simulator's true base velocity instead of the estimate
  // Privileged terrain access (ObsTerm::kTerrainMap): touchdown heights, footholds, swing clearance, body
  // height and pitch from the terrain instead of the plane through past footholds. Off: the blind controller.
  bool perceptive = false;
  PerceptionParams perception;
};

struct StandParams {
  double control_rate_hz = 50.0;     // as TrotParams::control_rate_hz
  double kp = 0.0;                  // 0: the robot's robot.json gains
  double kd = 0.0;
  bool gravity_feed_forward = true;  // the static torques that carry the weight on four feet (StandingTorques)
};

// Overrides the fields present in `j` (a JSON object). Throws InputError(file, "<path>.<key>", ...) on unknown keys,
// wrong types and values out of range (common/json_fields.h); `file` and `path` name the source in messages.
void FromJson(const nlohmann::json& j, TrotParams* params, const std::string& file = "",
              const std::string& path = "trot");
void FromJson(const nlohmann::json& j, StandParams* params, const std::string& file = "",
              const std::string& path = "stand");
nlohmann::json ToJson(const TrotParams& params);
nlohmann::json ToJson(const StandParams& params);

}  // namespace locobench::policies::builtin
