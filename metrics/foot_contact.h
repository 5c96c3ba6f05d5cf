// Foot contact metrics. Foot f is "in contact" at a sample when state.foot_normal_force_N[f] > 1 N (Isaac Lab
// feet_slide's threshold, isaaclab envs/mdp/rewards.py). Feet are indexed 0 FL, 1 FR, 2 RL, 3 RR; foot = kAllFeet pools them.
// All sums run over the steady samples (settle_window.h).
//
//   duty_factor (foot f) = (steady samples with f in contact) / (steady samples)   [-]
//     stance time over stride time, estimated over the whole steady part of the episode; kAllFeet: mean over feet.
//   foot_slip_mps = mean over (steady sample i, foot f in contact at i) of ‖(v_WF,x, v_WF,y)‖   [m/s]
//     Isaac Lab's feet_slide sums this over feet per step; the mean per stance foot-sample does not depend on how
//     many feet are down, so gaits compare. No foot ever in contact: missing, "no foot contact".
//   contact_schedule_agreement = mean over (steady sample i, foot f with finite desired_contact C_f,i) of
//     1 − |C_f,i − contact_f,i|   [-], contact ∈ {0, 1}; 1 = the feet follow the commanded gait (WTW's C(t),
//     policies/gait_clock.h, scored by the episode engine with the one gait clock). Missing, "no gait commanded", when desired_contact is never finite.
#pragma once

#include <array>
#include <string_view>

#include "metrics/episode_record.h"
#include "metrics/metric_value.h"

namespace locobench::metrics {

inline constexpr int kAllFeet = -1;
inline constexpr std::array<std::string_view, 4> kFootNames{"FL", "FR", "RL", "RR"};
inline constexpr double kContactForceThresholdN = 1.0;  // [N]

inline bool InContact(const EpisodeSample& sample, int foot) {
  return sample.state.foot_normal_force_N[static_cast<size_t>(foot)] > kContactForceThresholdN;
}

MetricValue DutyFactor(const EpisodeRecord& record, int foot);
MetricValue FootSlipMps(const EpisodeRecord& record);
MetricValue ContactScheduleAgreement(const EpisodeRecord& record);

}  // namespace locobench::metrics
