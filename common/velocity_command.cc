#include "common/velocity_command.h"

#include <algorithm>
#include <cmath>

namespace locobench {

int SegmentAt(const std::vector<CommandSegment>& schedule, double t_s) {
  int segment = 0;
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    if (schedule[i].start_s <= t_s + 1e-9) segment = static_cast<int>(i);
  }
  return segment;
}

double HeadingYawRate(double heading_rad, double yaw_rad) {
  // The error wrapped into [−π, π], as legged_gym's wrap_to_pi.
  const double error = std::remainder(heading_rad - yaw_rad, 2.0 * M_PI);
  return std::clamp(kHeadingGain_per_s * error, -kHeadingYawRateLimit_radps, kHeadingYawRateLimit_radps);
}

}  // namespace locobench
