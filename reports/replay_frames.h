// The motion of a 3D replay: every link's pose in the world, per frame, by forward kinematics
// (robots::ComputeLinkPoses) from a trace's base pose (p_WB_*_m, roll/pitch/yaw, R_WB = Rz(yaw) Ry(pitch) Rx(roll))
// and joint positions (<joint>_q_rad), resampled to a fixed frame rate.
#pragma once

#include <array>
#include <vector>

#include "reports/trace.h"
#include "robots/robot_model.h"

namespace locobench::reports {

struct ReplayFrames {
  double rate_hz = 25.0;
  double start_time_s = 0.0;  // trace time of frame 0
  int num_links = 0;
  // Per frame, per link in RobotModel::links() order: p_WL (x, y, z) [m] then the quaternion of R_WL (x, y, z, w):
  // poses[(frame * num_links + link) * 7 + k].
  std::vector<float> poses;
  int num_frames() const { return num_links == 0 ? 0 : static_cast<int>(poses.size() / (7 * num_links)); }
};

// Frame k shows the last trace sample at or before start + k / rate_hz, up to the last sample; samples with a
// non-finite pose (a diverged episode's end) are not shown. Throws InputError(source, column, …) when the trace lacks
// the base pose or one of the model's joints.
ReplayFrames MakeReplayFrames(const robots::RobotModel& model, const Trace& trace, const std::string& source,
                              double rate_hz = 25.0);

}  // namespace locobench::reports
