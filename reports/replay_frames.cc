#include "reports/replay_frames.h"

#include <cmath>

#include "common/error.h"
#include "robots/kinematics.h"

namespace locobench::reports {
namespace {

int RequiredColumn(const Trace& trace, const std::string& name, const std::string& source) {
  const int c = trace.ColumnIndex(name);
  if (c < 0) throw InputError(source, name, "column missing (needed for the 3D replay)");
  return c;
}

}  // namespace

ReplayFrames MakeReplayFrames(const robots::RobotModel& model, const Trace& trace, const std::string& source,
                              double rate_hz) {
  LOCO_DEMAND(rate_hz > 0.0, "MakeReplayFrames: rate must be positive");
  std::vector<int> base;
  for (const char* name : {"time_s", "p_WB_x_m", "p_WB_y_m", "p_WB_z_m", "roll_rad", "pitch_rad", "yaw_rad"}) {
    base.push_back(RequiredColumn(trace, name, source));
  }
  std::vector<int> joints;
  for (const robots::Joint& joint : model.joints())
    joints.push_back(RequiredColumn(trace, joint.name + "_q_rad", source));

  ReplayFrames frames;
  frames.rate_hz = rate_hz;
  frames.num_links = static_cast<int>(model.links().size());
  if (trace.rows.empty()) return frames;
  const auto time_of = [&](size_t row) { return trace.rows[row][static_cast<size_t>(base[0])]; };
  frames.start_time_s = time_of(0);
  const double end_time_s = time_of(trace.rows.size() - 1);
  if (!std::isfinite(frames.start_time_s) || !std::isfinite(end_time_s)) return frames;
  Eigen::VectorXd q(model.nq());
  size_t row = 0;
  for (int k = 0;; ++k) {
    const double t = frames.start_time_s + k / rate_hz;
    // Trace times are floats (7 digits: 20 s ± 1 µs): a sample within a thousandth of a frame after t counts as at t,
    // so that 25 Hz frames land on a 25 Hz or 50 Hz trace's own samples.
    const double tolerance_s = 1e-3 / rate_hz;
    while (row + 1 < trace.rows.size() && time_of(row + 1) <= t + tolerance_s) ++row;
    if (k > 0 && t > end_time_s + tolerance_s) break;
    const std::vector<double>& r = trace.rows[row];
    const auto at = [&r](int c) { return r[static_cast<size_t>(c)]; };
    Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
    X_WB.translation() = Eigen::Vector3d(at(base[1]), at(base[2]), at(base[3]));
    X_WB.linear() = (Eigen::AngleAxisd(at(base[6]), Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(at(base[5]), Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(at(base[4]), Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
    for (size_t j = 0; j < joints.size(); ++j) q[static_cast<Eigen::Index>(j)] = at(joints[j]);
    if (!X_WB.matrix().allFinite() || !q.allFinite()) break;
    for (const Eigen::Isometry3d& X_WL : robots::ComputeLinkPoses(model, X_WB, q)) {
      const Eigen::Quaterniond quat(X_WL.linear());
      const Eigen::Vector3d& p = X_WL.translation();
      for (double v : {p.x(), p.y(), p.z(), quat.x(), quat.y(), quat.z(), quat.w()}) {
        frames.poses.push_back(static_cast<float>(v));
      }
    }
  }
  return frames;
}

}  // namespace locobench::reports
