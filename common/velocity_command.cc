#include "common/velocity_command.h"

namespace locobench {

int SegmentAt(const std::vector<CommandSegment>& schedule, double t_s) {
  int segment = 0;
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    if (schedule[i].start_s <= t_s + 1e-9) segment = static_cast<int>(i);
  }
  return segment;
}

}  // namespace locobench
