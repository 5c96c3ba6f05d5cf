#include <gtest/gtest.h>

#include <cmath>

#include "metrics/base_posture.h"
#include "metrics/energy.h"
#include "metrics/torques.h"
#include "synthetic_record.h"

namespace locobench::metrics {
namespace {

using testing::kNq;
using testing::MakeConstantRecord;

EpisodeRecord MakeWorkingRecord() {
  EpisodeRecord r = MakeConstantRecord(5.0, 0.02, {0.5, 0.0, 0.0}, Eigen::Vector3d(0.5, 0.0, 0.0));
  for (EpisodeSample& s : r.samples) {
    s.state.tau = Eigen::VectorXd::Constant(kNq, 2.0);
    s.state.qd = Eigen::VectorXd::Constant(kNq, 0.5);
    s.state.qd[3] = -0.5;  // braking joint: |τ q̇| still counts
  }
  return r;
}

TEST(Energy, MechanicalPowerAndCostOfTransport) {
  const EpisodeRecord r = MakeWorkingRecord();
  EXPECT_NEAR(*MechPowerW(r).value, 12.0, 1e-12);  // 12 joints × |2 N m × 0.5 rad/s|
  EXPECT_NEAR(*CostOfTransport(r).value, 12.0 / (12.0 * 9.81 * 0.5), 1e-12);
}

TEST(Energy, StationaryRobotHasNoCostOfTransport) {
  EpisodeRecord r = MakeWorkingRecord();
  for (EpisodeSample& s : r.samples) s.state.v_WB_W.setZero();
  EXPECT_FALSE(CostOfTransport(r).has_value());
  EXPECT_EQ(CostOfTransport(r).status, "robot (nearly) stationary");
  r.total_mass_kg = 0.0;
  EXPECT_EQ(CostOfTransport(r).status, "total mass unknown");
}

TEST(Torques, PeakRmsSaturation) {
  EpisodeRecord r = MakeWorkingRecord();
  // Joint 0 at the 20 N m limit in every sample; joint 1 at −15 N m: peak 20, 1 of 12 joints saturated.
  for (EpisodeSample& s : r.samples) {
    s.state.tau[0] = 20.0;
    s.state.tau[1] = -15.0;
  }
  EXPECT_NEAR(*TorquePeakNm(r).value, 20.0, 1e-12);
  EXPECT_NEAR(*TorqueRmsNm(r).value, std::sqrt((400.0 + 225.0 + 10 * 4.0) / 12.0), 1e-12);
  EXPECT_NEAR(*TorqueSaturationRatio(r).value, 1.0 / 12.0, 1e-12);
  r.effort_limit = Eigen::VectorXd::Constant(kNq, std::numeric_limits<double>::infinity());
  EXPECT_EQ(TorqueSaturationRatio(r).status, "no finite effort limits");
}

TEST(Torques, JointLimitMargin) {
  EpisodeRecord r = MakeWorkingRecord();
  r.samples[100].state.q[5] = 0.93;  // 0.07 rad below the upper limit of 1 rad
  r.samples[200].state.q[7] = -0.9;  // 0.1 rad above the lower one
  EXPECT_NEAR(*JointLimitMarginRad(r).value, 0.07, 1e-12);
  r.samples[240].state.q[2] = -1.02;  // past the lower limit
  EXPECT_NEAR(*JointLimitMarginRad(r).value, -0.02, 1e-12);
}

TEST(BasePosture, RollPitchRmsAndHeightError) {
  EpisodeRecord r = MakeWorkingRecord();
  for (size_t i = 0; i < r.samples.size(); ++i) {
    EpisodeSample& s = r.samples[i];
    // Yawed by 0.7 rad (must not count), rolled 0.1 rad.
    s.state.R_WB = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX());
    s.terrain_height_under_base_m = 0.2;
    s.state.p_WB.z() = 0.2 + 0.3 + 0.05;  // 5 cm above nominal
  }
  EXPECT_NEAR(*BaseRollPitchRmsRad(r).value, 0.1, 1e-12);
  EXPECT_NEAR(*BaseHeightErrorM(r).value, 0.05, 1e-12);
  for (EpisodeSample& s : r.samples) s.state.R_WB = Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY());
  EXPECT_NEAR(*BaseRollPitchRmsRad(r).value, 0.2, 1e-12);
}

}  // namespace
}  // namespace locobench::metrics
