#include "metrics/metric_registry.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"
#include "synthetic_record.h"

namespace locobench::metrics {
namespace {

using testing::MakeConstantRecord;

TEST(MetricRegistry, ListsEveryIssueMetricByName) {
  const MetricRegistry r = MakeDefaultMetricRegistry();
  for (const char* name :
       {"lin_vel_error_mps", "yaw_rate_error_radps", "lin_vel_error_rms_mps", "yaw_rate_error_rms_radps", "distance_m",
        "progress_ratio", "time_to_fall_s", "success", "swing_apex_height_m", "swing_apex_height_m.FL",
        "foot_clearance_m.RR", "foot_slip_mps", "duty_factor", "contact_schedule_agreement", "mech_power_w",
        "cost_of_transport", "torque_peak_nm", "torque_rms_nm", "torque_saturation_ratio", "joint_limit_margin_rad",
        "base_roll_pitch_rms_rad", "base_height_error_m"}) {
    const MetricInfo* info = r.Find(name);
    ASSERT_NE(info, nullptr) << name;
    EXPECT_FALSE(info->unit.empty()) << name;
    EXPECT_FALSE(info->description.empty()) << name;
  }
  EXPECT_EQ(r.Find("no_such_metric"), nullptr);
  EXPECT_EQ(r.Find("lin_vel_error_mps.seg3"), r.Find("lin_vel_error_mps"));
}

TEST(MetricRegistry, RejectsDuplicates) {
  MetricRegistry r = MakeDefaultMetricRegistry();
  EXPECT_THROW(r.Add(MetricInfo{"distance_m", "m", "again", Better::kNeither, kNonNegative,
                                [](const EpisodeRecord&) { return MetricValue::Of(0.0); }}),
               InternalError);
}

TEST(MetricRegistry, ComputeAllGivesValuesOrStatusesNeverNaN) {
  EpisodeRecord rec = MakeConstantRecord(6.0, 0.02, {0.5, 0.0, 0.0}, Eigen::Vector3d(0.4, 0.0, 0.0));
  rec.command_change_times_s = {3.0};
  for (EpisodeSample& s : rec.samples) {
    if (s.state.time_s >= 3.0 - 1e-9) s.command_segment = 1;
  }
  const MetricMap m = ComputeEpisodeMetrics(rec);
  EXPECT_EQ(m.size(), MakeDefaultMetricRegistry().metrics().size() + 8);  // + 4 tracking keys × 2 segments
  EXPECT_NEAR(*m.at("lin_vel_error_mps").value, 0.1, 1e-12);
  EXPECT_NEAR(*m.at("lin_vel_error_mps.seg1").value, 0.1, 1e-12);
  EXPECT_FALSE(m.at("time_to_fall_s").has_value());
  const MetricRegistry registry = MakeDefaultMetricRegistry();
  for (const auto& [name, v] : m) {
    if (v.has_value()) {
      EXPECT_TRUE(std::isfinite(*v.value)) << name;
      EXPECT_TRUE(v.status.empty()) << name;
      // Within the range the registry declares (aggregate intervals are clamped to it).
      EXPECT_GE(*v.value, registry.Find(name)->range.lower) << name;
      EXPECT_LE(*v.value, registry.Find(name)->range.upper) << name;
    } else {
      EXPECT_FALSE(v.status.empty()) << name;
    }
  }
}

TEST(MetricValue, NonFiniteBecomesMissing) {
  const MetricValue v = MetricValue::Of(std::nan(""));
  EXPECT_FALSE(v.has_value());
  EXPECT_EQ(v.status, "non-finite result");
  EXPECT_FALSE(MetricValue::Of(INFINITY).has_value());
}

}  // namespace
}  // namespace locobench::metrics

namespace locobench::metrics {
namespace {

TEST(MetricRegistry, EmptyErrorEpisodeGivesStatusesNotCrashes) {
  EpisodeRecord rec;  // an episode that failed before its first step
  rec.termination = Termination::kError;
  rec.termination_detail = "policy file: obs: size 45, expected 48";
  const MetricMap m = ComputeEpisodeMetrics(rec);
  EXPECT_EQ(*m.at("success").value, 0.0);
  EXPECT_EQ(m.at("time_to_fall_s").status, "error");
  EXPECT_EQ(m.at("distance_m").status, "no samples");
  EXPECT_EQ(m.at("torque_peak_nm").status, "no torques recorded");
  for (const auto& [name, v] : m) {
    if (!v.has_value()) {
      EXPECT_FALSE(v.status.empty()) << name;
    }
  }
}

}  // namespace
}  // namespace locobench::metrics
