// The commanded base motion, one type for every room: policies read it, episodes record it, metrics score against it,
// suites and results.json schedule it.
#pragma once

#include <cstddef>
#include <vector>

namespace locobench {

// Commanded base motion in the yaw-aligned base frame Y (x forward, y left, z up along world z).
struct VelocityCommand {
  double vx_mps = 0.0;
  double vy_mps = 0.0;
  double yaw_rate_radps = 0.0;
};

// One piece of a command schedule: `command` is in force from start_s until the next segment starts.
struct CommandSegment {
  double start_s = 0.0;  // [s] from the start of the episode
  VelocityCommand command;
};

// Index of the segment in force at t_s in a schedule sorted by start_s (0 before the first start, and for an empty
// schedule). Starts within 1e-9 s of t_s count as reached, so a segment starting at a control step is in force at it.
int SegmentAt(const std::vector<CommandSegment>& schedule, double t_s);

}  // namespace locobench
