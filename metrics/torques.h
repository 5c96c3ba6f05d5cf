// Joint torques and joint-limit margins, over all samples (peaks matter during transients too) and joints j:
//   torque_peak_nm          = max_i,j |τ_j,i|                                              [N m]
//   torque_rms_nm           = sqrt(mean_i,j τ_j,i²)                                         [N m]
//   torque_saturation_ratio = #{(i, j): |τ_j,i| ≥ 0.99 τ_max,j} / #{(i, j)}                 [-]
//     τ_max = EpisodeRecord::effort_limit; joints with a non-finite or non-positive limit are left out (the 1 %
//     margin absorbs the clamp's rounding: the simulator clamps to exactly τ_max). No usable limit: missing.
//   joint_limit_margin_rad  = min_i,j min(q_j,i − lower_j, upper_j − q_j,i)                 [rad]
//     closest approach to a joint limit; negative when a limit was passed. Infinite limits (continuous joints)
//     are left out; none finite: missing, "no finite joint limits".
#pragma once

#include "metrics/episode_record.h"
#include "metrics/metric_value.h"

namespace locobench::metrics {

inline constexpr double kTorqueSaturationFraction = 0.99;

MetricValue TorquePeakNm(const EpisodeRecord& record);
MetricValue TorqueRmsNm(const EpisodeRecord& record);
MetricValue TorqueSaturationRatio(const EpisodeRecord& record);
MetricValue JointLimitMarginRad(const EpisodeRecord& record);

}  // namespace locobench::metrics
