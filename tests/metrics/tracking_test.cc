#include "metrics/tracking.h"

#include <gtest/gtest.h>

#include <cmath>

#include "metrics/settle_window.h"
#include "synthetic_record.h"

namespace locobench::metrics {
namespace {

using testing::MakeConstantRecord;

TEST(Tracking, ConstantErrorOfPointOneGivesPointOne) {
  // Commanded 0.5 m/s forward, walking at 0.4 m/s: every sample is 0.1 m/s off.
  const EpisodeRecord r = MakeConstantRecord(5.0, 0.02, {0.5, 0.0, 0.0}, Eigen::Vector3d(0.4, 0.0, 0.0));
  const TrackingErrors e = ComputeTracking(r);
  ASSERT_TRUE(e.lin_vel_error_mps.has_value());
  EXPECT_NEAR(*e.lin_vel_error_mps.value, 0.1, 1e-12);
  EXPECT_NEAR(*e.lin_vel_error_rms_mps.value, 0.1, 1e-12);
  EXPECT_NEAR(*e.yaw_rate_error_radps.value, 0.0, 1e-12);
  // 250 samples, the first 49 (t < 1 s) in the settle window: t = 1.00 s itself counts.
  EXPECT_EQ(e.n_samples, 201);
}

TEST(Tracking, UsesTheYawAlignedFrame) {
  // Heading 90 degrees: walking along world +y at 0.5 m/s is "forward" in the yaw-aligned frame.
  const EpisodeRecord r =
      MakeConstantRecord(3.0, 0.02, {0.5, 0.0, 0.0}, Eigen::Vector3d(0.0, 0.5, 0.0), M_PI / 2.0);
  EXPECT_NEAR(*ComputeTracking(r).lin_vel_error_mps.value, 0.0, 1e-12);
}

TEST(Tracking, IgnoresPitchOfTheBase) {
  // A pitched base walking horizontally: in the tilted base frame B the velocity has a z part, in Y it has none.
  EpisodeRecord r = MakeConstantRecord(3.0, 0.02, {0.5, 0.0, 0.0}, Eigen::Vector3d(0.5, 0.0, 0.0));
  for (EpisodeSample& s : r.samples) s.state.R_WB = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY());
  EXPECT_NEAR(*ComputeTracking(r).lin_vel_error_mps.value, 0.0, 1e-12);
}

TEST(Tracking, YawRateErrorAndRms) {
  EpisodeRecord r = MakeConstantRecord(4.0, 0.02, {0.0, 0.0, 1.0}, Eigen::Vector3d::Zero());
  // Alternate measured yaw rates 0.8 and 1.4: errors 0.2 and 0.4 → mean 0.3, RMS sqrt(0.1).
  for (size_t i = 0; i < r.samples.size(); ++i) r.samples[i].state.w_WB_W.z() = (i % 2 == 0) ? 0.8 : 1.4;
  const TrackingErrors e = ComputeTracking(r);
  EXPECT_NEAR(*e.yaw_rate_error_radps.value, 0.3, 1e-3);  // odd count of steady samples: not exactly balanced
  EXPECT_NEAR(*e.yaw_rate_error_rms_radps.value, std::sqrt(0.1), 1e-3);
}

TEST(Tracking, SettleWindowAfterCommandChangeIsExcluded) {
  // 0–5 s: 0.5 m/s commanded, tracked perfectly; from 5 s: 1.0 m/s commanded, the robot needs 0.5 s to speed up,
  // then tracks with a 0.2 m/s error. The transient lies inside the 1 s settle window after the change.
  EpisodeRecord r = MakeConstantRecord(10.0, 0.02, {0.5, 0.0, 0.0}, Eigen::Vector3d(0.5, 0.0, 0.0));
  r.command_change_times_s = {5.0};
  for (EpisodeSample& s : r.samples) {
    if (s.state.time_s >= 5.0 - 1e-9) {
      s.command.vx_mps = 1.0;
      s.command_segment = 1;
      s.state.v_WB_W.x() = s.state.time_s < 5.5 ? 0.0 : 0.8;
    }
  }
  const std::vector<TrackingErrors> seg = ComputeTrackingPerSegment(r);
  ASSERT_EQ(seg.size(), 2u);
  EXPECT_NEAR(*seg[0].lin_vel_error_mps.value, 0.0, 1e-12);
  EXPECT_NEAR(*seg[1].lin_vel_error_mps.value, 0.2, 1e-12);
  // Whole episode: segment 0 has 200 steady samples (1.00–4.98 s) with error 0, segment 1 has 201 (6.00–10.00 s)
  // with 0.2.
  EXPECT_NEAR(*ComputeTracking(r).lin_vel_error_mps.value, 0.2 * 201.0 / 401.0, 1e-12);
}

TEST(Tracking, NoSteadySampleIsMissingNotNaN) {
  const EpisodeRecord r = MakeConstantRecord(0.5, 0.02, {0.5, 0.0, 0.0}, Eigen::Vector3d::Zero());
  const TrackingErrors e = ComputeTracking(r);
  EXPECT_FALSE(e.lin_vel_error_mps.has_value());
  EXPECT_EQ(e.lin_vel_error_mps.status, "no steady samples");
}

TEST(SettleWindow, MaskMarksTheFirstSecondAndAfterChanges) {
  EpisodeRecord r = MakeConstantRecord(4.0, 0.5, {}, Eigen::Vector3d::Zero());  // t = 0.5, 1.0, ..., 4.0
  r.command_change_times_s = {2.5};
  const std::vector<bool> m = SteadySampleMask(r);
  const std::vector<bool> expected{false, true, true, true, false, false, true, true};
  EXPECT_EQ(m, expected);
}

}  // namespace
}  // namespace locobench::metrics
