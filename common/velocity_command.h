// The commanded base motion, one type for every room: policies read it, episodes record it, metrics score against it,
// suites and results.json schedule it.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

namespace locobench {

// Commanded base motion in the yaw-aligned base frame Y (x forward, y left, z up along world z).
struct VelocityCommand {
  double vx_mps = 0.0;
  double vy_mps = 0.0;
  double yaw_rate_radps = 0.0;
};

// legged_gym's heading mode: yaw_rate = clip(kHeadingGain · wrap(heading − yaw), ±kHeadingYawRateLimit).
inline constexpr double kHeadingGain_per_s = 0.5;
inline constexpr double kHeadingYawRateLimit_radps = 1.0;

// One piece of a command schedule: `command` is in force from start_s until the next segment starts. With
// heading_rad set, its yaw rate is not used: at every control step the yaw-rate command is HeadingYawRate(heading,
// the base's yaw), so the robot turns to a world heading and walks straight (training's commands.heading_command).
struct CommandSegment {
  CommandSegment() = default;
  CommandSegment(double start, VelocityCommand velocity, std::optional<double> heading = std::nullopt)
      : start_s(start), command(velocity), heading_rad(heading) {}

  double start_s = 0.0;  // [s] from the start of the episode
  VelocityCommand command;
  std::optional<double> heading_rad;  // world yaw to hold [rad]
};

// The yaw-rate command that turns a base at yaw_rad towards heading_rad (legged_gym's heading mode).
double HeadingYawRate(double heading_rad, double yaw_rad);

// Index of the segment in force at t_s in a schedule sorted by start_s (0 before the first start, and for an empty
// schedule). Starts within 1e-9 s of t_s count as reached, so a segment starting at a control step is in force at it.
int SegmentAt(const std::vector<CommandSegment>& schedule, double t_s);

}  // namespace locobench
