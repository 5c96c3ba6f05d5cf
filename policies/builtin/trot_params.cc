#include "policies/builtin/trot_params.h"

#include <nlohmann/json.hpp>

#include "common/json_fields.h"

namespace locobench::policies::builtin {

namespace {
// Gains, feedback factors, weights and caps: none of a 10–50 kg robot's controllers comes near 10⁶; the bound makes a
// typo or an overflowing number (1e300) an error when the file is read.
constexpr Range kGain{0.0, 1e6};
}  // namespace

// One Serialize per struct drives reading and writing (common/json_fields.h), so the two can never disagree about a
// field's name; the ranges reject values no robot could use (0 where the comment in trot_params.h says it derives one).
template <class Archive>
void Serialize(Archive* a, BodyPdGains* p) {
  a->Visit("kp_height", &p->kp_height, kGain);
  a->Visit("kd_height", &p->kd_height, kGain);
  a->Visit("kp_attitude", &p->kp_attitude, kGain);
  a->Visit("kd_attitude", &p->kd_attitude, kGain);
  a->Visit("kd_yaw_rate", &p->kd_yaw_rate, kGain);
  a->Visit("kd_velocity", &p->kd_velocity, kGain);
}

template <class Archive>
void Serialize(Archive* a, StanceForceParams* p) {
  a->Visit("friction_coefficient", &p->friction_coefficient, Range{0.0, 10.0});
  a->Visit("regularisation", &p->regularisation, kGain);
  a->Visit("min_weight", &p->min_weight, Range{0.0, 1.0});
  a->Visit("moment_weight", &p->moment_weight, kGain);
  a->Visit("torque_limit_fraction", &p->torque_limit_fraction, Range{0.0, 1.0});
}

template <class Archive>
void Serialize(Archive* a, VelocityEstimatorParams* p) {
  a->Visit("time_constant_s", &p->time_constant_s, Range{1e-4, 10.0});
  a->Visit("min_weight", &p->min_weight, Range{0.0, 1.0});
}

template <class Archive>
void Serialize(Archive* a, FootholdSearchParams* p) {
  a->Visit("search_radius_m", &p->search_radius_m, Range{0.0, 1.0});
  a->Visit("grid_m", &p->grid_m, Range{1e-3, 1.0});
  a->Visit("edge_margin_m", &p->edge_margin_m, Range{0.0, 1.0});
  a->Visit("max_edge_step_m", &p->max_edge_step_m, Range{0.0, 1.0});
  a->Visit("max_drop_m", &p->max_drop_m, Range{0.0, 10.0});
}

template <class Archive>
void Serialize(Archive* a, LiftFirstTiming* p) {
  a->Visit("apex_hold", &p->apex_hold, Range{0.0, 1.0});
  a->Visit("min_vertical", &p->min_vertical, Range{1e-3, 0.5});
  a->Visit("xy_start", &p->xy_start, Range{0.0, 1.0});
  a->Visit("xy_end", &p->xy_end, Range{0.0, 1.0});
  if (Archive::kReading && !(p->apex_hold + 2.0 * p->min_vertical <= 1.0)) {
    a->Fail("apex_hold", "with twice min_vertical must not exceed 1");
  }
  if (Archive::kReading && !(p->xy_start < p->xy_end)) a->Fail("xy_end", "must be greater than xy_start");
}

template <class Archive>
void Serialize(Archive* a, PerceptionParams* p) {
  a->Visit("frequency_hz", &p->frequency_hz, Range{0.0, 10.0});
  a->Visit("kp_attitude", &p->kp_attitude, kGain);
  a->Visit("kd_velocity", &p->kd_velocity, kGain);
  a->Visit("stance_ratio", &p->stance_ratio, Range{0.0, 0.95});
  a->Visit("torque_limit_fraction", &p->torque_limit_fraction, Range{0.0, 1.0});
  a->Nested("foothold", &p->foothold);
  a->Visit("foothold_freeze_progress", &p->foothold_freeze_progress, Range{0.0, 1.0});
  a->Visit("foothold_hysteresis_m", &p->foothold_hysteresis_m, Range{0.0, 1.0});
  a->Visit("clearance_m", &p->clearance_m, Range{0.0, 1.0});
  a->Visit("min_lift_m", &p->min_lift_m, Range{0.0, 1.0});
  a->Nested("swing", &p->swing);
  a->Visit("swing_floor_m", &p->swing_floor_m, Range{0.0, 0.2});
  a->Visit("support_padding_m", &p->support_padding_m, Range{0.0, 1.0});
  a->Visit("follow_footholds", &p->follow_footholds);
  a->Visit("pitch_follow", &p->pitch_follow, Range{0.0, 2.0});
  a->Visit("max_pitch_rad", &p->max_pitch_rad, Range{0.0, 1.5});
  a->Visit("slope_time_constant_s", &p->slope_time_constant_s, Range{1e-3, 100.0});
  a->Visit("descent_height_per_slope_m", &p->descent_height_per_slope_m, Range{0.0, 1.0});
  a->Visit("climb_height_per_slope_m", &p->climb_height_per_slope_m, Range{-0.5, 1.0});
  a->Visit("steep_slope", &p->steep_slope, Range{0.0, 10.0});
  a->Visit("climb_speed_mps", &p->climb_speed_mps, Range{0.0, 10.0});
  a->Visit("descent_speed_mps", &p->descent_speed_mps, Range{0.0, 10.0});
}

template <class Archive>
void Serialize(Archive* a, TrotParams* p) {
  a->Visit("gait", &p->gait);
  a->Visit("frequency_hz", &p->frequency_hz, Range{0.1, 10.0});
  a->Visit("stance_ratio", &p->stance_ratio, Range{0.05, 0.95});
  a->Visit("swing_height_m", &p->swing_height_m, Range{0.0, 1.0});
  a->Visit("contact_sigma", &p->contact_sigma, Range{1e-3, 1.0});
  a->Visit("use_gait_command", &p->use_gait_command);
  a->Visit("stand_time_s", &p->stand_time_s, Range{0.0, 3600.0});
  a->Visit("control_rate_hz", &p->control_rate_hz, Range{1.0, 10000.0});
  a->Visit("stance_width_m", &p->stance_width_m, Range{0.0, 5.0});
  a->Visit("stance_length_m", &p->stance_length_m, Range{0.0, 5.0});
  a->Visit("stance_x_offset_m", &p->stance_x_offset_m, Range{-1.0, 1.0});
  a->Visit("body_height_m", &p->body_height_m, Range{0.0, 5.0});
  a->Visit("estimate_ground_slope", &p->estimate_ground_slope);
  a->Visit("ground_slope_time_constant_s", &p->ground_slope_time_constant_s, Range{1e-3, 100.0});
  a->Visit("max_ground_slope", &p->max_ground_slope, Range{0.0, 10.0});
  a->Visit("velocity_feedback_s", &p->velocity_feedback_s, Range{0.0, 10.0});
  a->Visit("max_feedback_step_m", &p->max_feedback_step_m, Range{0.0, 5.0});
  a->Visit("stance_velocity_gain", &p->stance_velocity_gain, kGain);
  a->Visit("velocity_integral_gain", &p->velocity_integral_gain, kGain);
  a->Visit("max_velocity_correction_mps", &p->max_velocity_correction_mps, kGain);
  a->Visit("yaw_rate_gain", &p->yaw_rate_gain, kGain);
  a->Visit("yaw_rate_integral_gain", &p->yaw_rate_integral_gain, kGain);
  a->Visit("max_yaw_rate_correction_radps", &p->max_yaw_rate_correction_radps, kGain);
  a->Visit("max_linear_accel_mps2", &p->max_linear_accel_mps2, Range{1e-3, 1000.0});
  a->Visit("max_yaw_accel_radps2", &p->max_yaw_accel_radps2, Range{1e-3, 1000.0});
  a->Visit("stance_kp", &p->stance_kp, kGain);
  a->Visit("stance_kd", &p->stance_kd, kGain);
  a->Visit("swing_kp", &p->swing_kp, kGain);
  a->Visit("swing_kd", &p->swing_kd, kGain);
  a->Visit("force_feed_forward", &p->force_feed_forward);
  a->Visit("damping_feed_forward", &p->damping_feed_forward);
  a->Visit("extension_ratio", &p->extension_ratio, Range{0.1, 1.0});
  a->Visit("attitude_target_blend", &p->attitude_target_blend, Range{0.0, 1.0});
  a->Nested("body", &p->body);
  a->Nested("force", &p->force);
  a->Nested("estimator", &p->estimator);
  a->Visit("privileged", &p->privileged);
  a->Visit("perceptive", &p->perceptive);
  a->Nested("perception", &p->perception);
  if (Archive::kReading && p->gait != "trot" && p->gait != "pace" && p->gait != "bound" && p->gait != "pronk") {
    a->Fail("gait", "must be one of trot, pace, bound, pronk, got '" + p->gait + "'");
  }
}

template <class Archive>
void Serialize(Archive* a, StandParams* p) {
  a->Visit("control_rate_hz", &p->control_rate_hz, Range{1.0, 10000.0});
  a->Visit("kp", &p->kp, kGain);
  a->Visit("kd", &p->kd, kGain);
  a->Visit("gravity_feed_forward", &p->gravity_feed_forward);
}

// Both read into a copy and assign only on success: a rejected file leaves the parameters as they were.
void FromJson(const nlohmann::json& j, TrotParams* params, const std::string& file, const std::string& path) {
  TrotParams p = *params;
  ReadJsonObject(j, file, path, &p);
  *params = p;
}

void FromJson(const nlohmann::json& j, StandParams* params, const std::string& file, const std::string& path) {
  StandParams p = *params;
  ReadJsonObject(j, file, path, &p);
  *params = p;
}

nlohmann::json ToJson(const TrotParams& params) { return WriteJsonObject(params); }
nlohmann::json ToJson(const StandParams& params) { return WriteJsonObject(params); }

}  // namespace locobench::policies::builtin
