// The replay's link poses (reports/replay_frames.h) against forward kinematics of the same base pose and joint
// positions, resampled from a 50 Hz trace to 25 Hz frames.
#include "reports/replay_frames.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/error.h"
#include "robots/kinematics.h"
#include "robots/robot_loader.h"

namespace locobench::reports {
namespace {

// A trace of `rows` samples at 50 Hz: the base moving, rolling, pitching and turning, every joint swinging. Times are
// floats, as trace files keep them (0.06 reads back as 0.0599999987…).
Trace MovingTrace(const robots::RobotModel& model, int rows) {
  Trace trace;
  trace.columns = {"time_s", "p_WB_x_m", "p_WB_y_m", "p_WB_z_m", "roll_rad", "pitch_rad", "yaw_rad", "vx_mps"};
  for (const robots::Joint& joint : model.joints()) trace.columns.push_back(joint.name + "_q_rad");
  for (int i = 0; i < rows; ++i) {
    const double t = static_cast<float>(0.02 * (i + 1));
    std::vector<double> row{
        t, 0.4 * t, 0.1 * t, 0.3 + 0.02 * std::sin(9 * t), 0.1 * std::sin(3 * t), -0.2 * std::cos(2 * t), 0.7 * t, 0.4};
    for (int j = 0; j < model.nq(); ++j) row.push_back(0.5 * std::sin(4 * t + j));
    trace.rows.push_back(row);
  }
  return trace;
}

Eigen::Isometry3d BasePose(const std::vector<double>& row) {
  // R_WB = Rz(yaw) Ry(pitch) Rx(roll), as the trace's roll/pitch/yaw are defined (metrics/base_frames.h).
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation() = Eigen::Vector3d(row[1], row[2], row[3]);
  X_WB.linear() =
      (Eigen::AngleAxisd(row[6], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(row[5], Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(row[4], Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  return X_WB;
}

TEST(ReplayFramesTest, EveryFrameIsForwardKinematicsOfItsTraceSample) {
  const robots::RobotModel model = robots::LoadRobot("go1");
  const Trace trace = MovingTrace(model, 100);  // 0.02 … 2.00 s
  const ReplayFrames frames = MakeReplayFrames(model, trace, "t.csv", 25.0);
  const int links = static_cast<int>(model.links().size());
  ASSERT_EQ(frames.num_links, links);
  ASSERT_EQ(frames.num_frames(), 50);  // 0.02 s + k / 25 up to 2.00 s: k = 0 … 49
  EXPECT_DOUBLE_EQ(frames.start_time_s, static_cast<float>(0.02));
  for (int k = 0; k < frames.num_frames(); ++k) {
    const std::vector<double>& row = trace.rows[static_cast<size_t>(2 * k)];  // 25 Hz: every other 50 Hz sample
    Eigen::VectorXd q(model.nq());
    for (int j = 0; j < model.nq(); ++j) q[j] = row[static_cast<size_t>(8 + j)];
    const std::vector<Eigen::Isometry3d> X_WL = robots::ComputeLinkPoses(model, BasePose(row), q);
    for (int l = 0; l < links; ++l) {
      const float* p = &frames.poses[static_cast<size_t>((k * links + l) * 7)];
      EXPECT_LT((Eigen::Vector3d(p[0], p[1], p[2]) - X_WL[l].translation()).norm(), 1e-6) << k << " " << l;
      const Eigen::Quaterniond quat(p[6], p[3], p[4], p[5]);
      EXPECT_LT(quat.angularDistance(Eigen::Quaterniond(X_WL[l].linear())), 1e-5) << k << " " << l;
    }
  }
}

TEST(ReplayFramesTest, ADivergedEndIsCutAndAMissingJointIsNamed) {
  const robots::RobotModel model = robots::LoadRobot("go1");
  Trace trace = MovingTrace(model, 50);
  trace.rows[30][3] = std::numeric_limits<double>::quiet_NaN();               // z at 0.62 s
  EXPECT_EQ(MakeReplayFrames(model, trace, "t.csv", 25.0).num_frames(), 15);  // frames at 0.02 … 0.58 s

  const std::string joint = model.joints()[3].name + "_q_rad";
  trace.columns[static_cast<size_t>(trace.ColumnIndex(joint))] = "other";
  try {
    MakeReplayFrames(model, trace, "t.csv", 25.0);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), "t.csv");
    EXPECT_EQ(error.field(), joint);
  }
}

}  // namespace
}  // namespace locobench::reports
