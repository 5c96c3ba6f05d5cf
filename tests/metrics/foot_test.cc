#include <gtest/gtest.h>

#include <cmath>

#include "metrics/foot_contact.h"
#include "metrics/foot_swing.h"
#include "synthetic_record.h"

namespace locobench::metrics {
namespace {

using testing::MakeConstantRecord;

constexpr int kStance = 9;   // samples per stance of FL
constexpr int kSwing = 11;   // samples per swing of FL
constexpr double kStepTopM = 0.1;  // the robot stands on a 0.1 m high plateau

// Height of FL over the terrain at the k-th swing sample: 0.02 m (foot radius) + a sine arch peaking at 0.08 m.
double SwingHeightM(int k) { return 0.02 + 0.08 * std::sin(M_PI * (k + 1) / (kSwing + 1)); }

// FL steps with period 20 samples (stance first); the other feet stand. 500 samples = 25 full periods.
EpisodeRecord MakeSteppingRecord() {
  EpisodeRecord r = MakeConstantRecord(10.0, 0.02, {0.5, 0.0, 0.0}, Eigen::Vector3d(0.5, 0.0, 0.0));
  r.settle_window_s = 0.0;  // every sample counts, so ratios are exact
  for (size_t i = 0; i < r.samples.size(); ++i) {
    EpisodeSample& s = r.samples[i];
    const int phase = static_cast<int>(i % (kStance + kSwing));
    for (size_t f = 0; f < 4; ++f) {
      s.terrain_height_under_foot_m[f] = kStepTopM;
      s.state.p_WF[f].z() = kStepTopM + 0.02;
      s.state.v_WF[f] = Eigen::Vector3d(0.03, 0.04, 0.0);  // 0.05 m/s horizontal slip while in contact
    }
    const bool swing = phase >= kStance;
    s.state.foot_normal_force_N[0] = swing ? 0.0 : 40.0;
    if (swing) {
      s.state.p_WF[0].z() = kStepTopM + SwingHeightM(phase - kStance);
      s.state.v_WF[0] = Eigen::Vector3d(1.0, 0.0, 0.3);  // fast in the air: not slip
    }
    s.desired_contact = {swing ? 0.0 : 1.0, 1.0, 1.0, 1.0};
  }
  return r;
}

TEST(FootSwing, KnownApexOverTheTerrain) {
  const EpisodeRecord r = MakeSteppingRecord();
  const std::vector<Swing> swings = FindSwings(r, 0);
  // 25 swings; the last has no touchdown sample (the episode ends in it), so 24 are complete.
  ASSERT_EQ(swings.size(), 24u);
  EXPECT_EQ(swings[0].begin, static_cast<size_t>(kStance));
  EXPECT_EQ(swings[0].end - swings[0].begin, static_cast<size_t>(kSwing));
  EXPECT_NEAR(swings[0].apex_m, 0.10, 1e-12);  // sin(π 6/12) = 1 at the middle sample
  ASSERT_TRUE(SwingApexHeightM(r, 0).has_value());
  EXPECT_NEAR(*SwingApexHeightM(r, 0).value, 0.10, 1e-12);
  // Clearance: minimum over the middle half (swing samples 2..8): the arch at samples 2 and 8.
  EXPECT_NEAR(*FootClearanceM(r, 0).value, SwingHeightM(2), 1e-12);
  // Standing feet never swing.
  EXPECT_FALSE(SwingApexHeightM(r, 1).has_value());
  EXPECT_EQ(SwingApexHeightM(r, 1).status, "no complete swing");
  // All feet pooled: only FL's swings.
  EXPECT_NEAR(*SwingApexHeightM(r, kAllFeet).value, 0.10, 1e-12);
}

TEST(FootSwing, ClearanceDropsOverAStairEdge) {
  EpisodeRecord r = MakeSteppingRecord();
  // In the first swing the terrain under FL rises by 0.05 m at the swing's middle sample (a stair edge).
  const size_t mid = kStance + kSwing / 2;
  r.samples[mid].terrain_height_under_foot_m[0] += 0.05;
  const std::vector<Swing> swings = FindSwings(r, 0);
  EXPECT_NEAR(swings[0].clearance_m, 0.10 - 0.05, 1e-12);
  EXPECT_NEAR(swings[1].clearance_m, SwingHeightM(2), 1e-12);
}

TEST(FootSwing, SwingCutByTheEpisodeStartIsNotCounted) {
  EpisodeRecord r = MakeSteppingRecord();
  // Spawned in the air: FL airborne for the first 5 samples, then the regular pattern.
  for (size_t i = 0; i < 5; ++i) r.samples[i].state.foot_normal_force_N[0] = 0.0;
  EXPECT_EQ(FindSwings(r, 0).size(), 24u);
  EXPECT_EQ(FindSwings(r, 0).front().begin, static_cast<size_t>(kStance));
}

TEST(FootContact, DutyFactorSlipAndAgreement) {
  EpisodeRecord r = MakeSteppingRecord();
  EXPECT_NEAR(*DutyFactor(r, 0).value, 9.0 / 20.0, 1e-12);
  EXPECT_NEAR(*DutyFactor(r, 1).value, 1.0, 1e-12);
  EXPECT_NEAR(*DutyFactor(r, kAllFeet).value, (0.45 + 3.0) / 4.0, 1e-12);
  EXPECT_NEAR(*FootSlipMps(r).value, 0.05, 1e-12);
  EXPECT_NEAR(*ContactScheduleAgreement(r).value, 1.0, 1e-12);
  for (EpisodeSample& s : r.samples) s.desired_contact = {0.5, 0.5, 0.5, 0.5};
  EXPECT_NEAR(*ContactScheduleAgreement(r).value, 0.5, 1e-12);
}

TEST(FootContact, ForceAtOneNewtonIsNotContact) {
  EpisodeRecord r = MakeSteppingRecord();
  for (EpisodeSample& s : r.samples) s.state.foot_normal_force_N = {1.0, 1.0, 1.0, 1.0};
  EXPECT_NEAR(*DutyFactor(r, kAllFeet).value, 0.0, 1e-12);
  EXPECT_EQ(FootSlipMps(r).status, "no foot contact");
}

TEST(FootContact, NoGaitCommandedIsMissing) {
  const EpisodeRecord r = MakeConstantRecord(5.0, 0.02, {0.5, 0.0, 0.0}, Eigen::Vector3d(0.5, 0.0, 0.0));
  EXPECT_FALSE(ContactScheduleAgreement(r).has_value());
  EXPECT_EQ(ContactScheduleAgreement(r).status, "no gait commanded");
}

}  // namespace
}  // namespace locobench::metrics
