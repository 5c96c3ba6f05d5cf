#include "metrics/metric_registry.h"

#include "common/error.h"
#include "metrics/base_posture.h"
#include "metrics/energy.h"
#include "metrics/falls.h"
#include "metrics/foot_contact.h"
#include "metrics/foot_swing.h"
#include "metrics/progress.h"
#include "metrics/torques.h"
#include "metrics/tracking.h"

namespace locobench::metrics {

void MetricRegistry::Add(MetricInfo info) {
  LOCO_DEMAND(Find(info.name) == nullptr, "duplicate metric name " + info.name);
  LOCO_DEMAND(static_cast<bool>(info.compute), "metric without a function: " + info.name);
  metrics_.push_back(std::move(info));
}

const MetricInfo* MetricRegistry::Find(std::string_view name) const {
  const size_t seg = name.find(".seg");
  if (seg != std::string_view::npos) name = name.substr(0, seg);
  for (const MetricInfo& m : metrics_) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

MetricMap MetricRegistry::ComputeAll(const EpisodeRecord& record) const {
  MetricMap out;
  for (const MetricInfo& m : metrics_) out[m.name] = m.compute(record);
  const std::vector<TrackingErrors> segments = ComputeTrackingPerSegment(record);
  if (segments.size() >= 2) {
    for (size_t k = 0; k < segments.size(); ++k) {
      const std::string suffix = ".seg" + std::to_string(k);
      out["lin_vel_error_mps" + suffix] = segments[k].lin_vel_error_mps;
      out["lin_vel_error_rms_mps" + suffix] = segments[k].lin_vel_error_rms_mps;
      out["yaw_rate_error_radps" + suffix] = segments[k].yaw_rate_error_radps;
      out["yaw_rate_error_rms_radps" + suffix] = segments[k].yaw_rate_error_rms_radps;
    }
  }
  return out;
}

MetricRegistry MakeDefaultMetricRegistry() {
  MetricRegistry r;
  const auto add = [&r](std::string name, std::string unit, std::string description, Better better, MetricRange range,
                        std::function<MetricValue(const EpisodeRecord&)> f) {
    r.Add(MetricInfo{std::move(name), std::move(unit), std::move(description), better, range, std::move(f)});
  };
  // Tracking (tracking.h).
  add("lin_vel_error_mps", "m/s", "mean planar velocity error, yaw-aligned frame", Better::kLower, kNonNegative,
      [](const EpisodeRecord& e) { return ComputeTracking(e).lin_vel_error_mps; });
  add("lin_vel_error_rms_mps", "m/s", "RMS planar velocity error, yaw-aligned frame", Better::kLower, kNonNegative,
      [](const EpisodeRecord& e) { return ComputeTracking(e).lin_vel_error_rms_mps; });
  add("yaw_rate_error_radps", "rad/s", "mean absolute yaw-rate error", Better::kLower, kNonNegative,
      [](const EpisodeRecord& e) { return ComputeTracking(e).yaw_rate_error_radps; });
  add("yaw_rate_error_rms_radps", "rad/s", "RMS yaw-rate error", Better::kLower, kNonNegative,
      [](const EpisodeRecord& e) { return ComputeTracking(e).yaw_rate_error_rms_radps; });
  // Progress, falls, success (progress.h, falls.h).
  add("distance_m", "m", "net horizontal base displacement", Better::kNeither, kNonNegative, DistanceM);
  add("progress_ratio", "-", "distance along the command / commanded distance", Better::kHigher, kUnbounded,
      ProgressRatio);
  add("time_to_fall_s", "s", "time of the fall; null without one", Better::kHigher, kNonNegative, TimeToFallS);
  add("fell", "-", "1 if the episode ended by a fall", Better::kLower, kFraction, Fell);
  add("success", "-", "1 if no termination and progress_ratio >= 0.5", Better::kHigher, kFraction, Success);
  // Feet (foot_swing.h, foot_contact.h).
  add("swing_apex_height_m", "m", "mean swing apex over the terrain, all feet", Better::kNeither, kUnbounded,
      [](const EpisodeRecord& e) { return SwingApexHeightM(e, kAllFeet); });
  add("foot_clearance_m", "m", "mean mid-swing minimum height over the terrain, all feet", Better::kHigher, kUnbounded,
      [](const EpisodeRecord& e) { return FootClearanceM(e, kAllFeet); });
  for (int f = 0; f < 4; ++f) {
    const std::string foot(kFootNames[static_cast<size_t>(f)]);
    add("swing_apex_height_m." + foot, "m", "mean swing apex over the terrain, " + foot, Better::kNeither, kUnbounded,
        [f](const EpisodeRecord& e) { return SwingApexHeightM(e, f); });
    add("foot_clearance_m." + foot, "m", "mean mid-swing minimum height over the terrain, " + foot, Better::kHigher,
        kUnbounded, [f](const EpisodeRecord& e) { return FootClearanceM(e, f); });
  }
  add("foot_slip_mps", "m/s", "mean horizontal speed of feet in contact", Better::kLower, kNonNegative, FootSlipMps);
  add("duty_factor", "-", "fraction of time in contact, mean over feet", Better::kNeither, kFraction,
      [](const EpisodeRecord& e) { return DutyFactor(e, kAllFeet); });
  for (int f = 0; f < 4; ++f) {
    const std::string foot(kFootNames[static_cast<size_t>(f)]);
    add("duty_factor." + foot, "-", "fraction of time in contact, " + foot, Better::kNeither, kFraction,
        [f](const EpisodeRecord& e) { return DutyFactor(e, f); });
  }
  add("contact_schedule_agreement", "-", "1 - |desired - actual contact|, mean; null without a gait", Better::kHigher,
      kFraction, ContactScheduleAgreement);
  // Energy and actuation (energy.h, torques.h).
  add("mech_power_w", "W", "mean sum over joints of |tau * qdot|", Better::kLower, kNonNegative, MechPowerW);
  add("cost_of_transport", "-", "mech_power_w / (m g v)", Better::kLower, kNonNegative, CostOfTransport);
  add("torque_peak_nm", "N m", "largest |tau| of any joint", Better::kLower, kNonNegative, TorquePeakNm);
  add("torque_rms_nm", "N m", "RMS torque over samples and joints", Better::kLower, kNonNegative, TorqueRmsNm);
  add("torque_saturation_ratio", "-", "fraction of joint-samples at >= 99 % of the effort limit", Better::kLower,
      kFraction, TorqueSaturationRatio);
  add("joint_limit_margin_rad", "rad", "closest approach to a joint limit", Better::kHigher, kUnbounded,
      JointLimitMarginRad);
  // Base (base_posture.h).
  add("base_roll_pitch_rms_rad", "rad", "RMS of roll and pitch", Better::kLower, kNonNegative, BaseRollPitchRmsRad);
  add("base_height_error_m", "m", "RMS base height error over the terrain", Better::kLower, kNonNegative,
      BaseHeightErrorM);
  return r;
}

MetricMap ComputeEpisodeMetrics(const EpisodeRecord& record) { return MakeDefaultMetricRegistry().ComputeAll(record); }

}  // namespace locobench::metrics
