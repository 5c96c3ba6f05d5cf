// Commands c_t (v_x, v_y, ω_z) and gaits g_t (phase offsets, frequency, stance ratio, body height, swing height) drawn
// per episode and again every `resample_interval_s` within it, in walk-these-ways' ranges (go1_gym/envs/go1
// train config: lin_vel_x [−1, 1], lin_vel_y [−0.6, 0.6], ang_vel_yaw [−1, 1], gait_frequency [2, 4] Hz,
// durations 0.5, body_height_cmd [−0.25, 0.15] m about the nominal height, footswing_height [0.03, 0.35] m; gaits
// pronk, trot, pace, bound) and legged_gym's resampling time (10 s). Pure functions of the caller's generator.
#pragma once

#include <optional>
#include <vector>

#include "policies/gait_clock.h"
#include "policies/policy.h"
#include "common/random.h"

namespace locobench::train {

struct Range {
  double lo = 0.0, hi = 0.0;
};

struct CommandRanges {
  Range vx_mps{-1.0, 1.0};
  Range vy_mps{-0.6, 0.6};
  Range yaw_rate_radps{-1.0, 1.0};
  Range frequency_hz{2.0, 4.0};
  Range stance_ratio{0.5, 0.5};
  Range body_height_offset_m{-0.25, 0.15};  // added to nominal_body_height_m
  Range swing_height_m{0.03, 0.35};
  double nominal_body_height_m = 0.30;      // walk-these-ways' Go1; the robot's own for others
  // Gaits drawn with equal probability. Default: trot only, the teacher's gait (builtin:trot) for the warm start;
  // walk-these-ways trains all four.
  std::vector<policies::Gait> gaits{policies::Gait::kTrot};
  double resample_interval_s = 10.0;
  // legged_gym's heading mode: each draw also takes a world heading, and the episode turns the yaw-rate command
  // towards it at every control step (CommandSegment::heading_rad), so the robot walks straight lines; the drawn yaw
  // rate is then not used.
  bool heading_command = false;
  Range heading_rad{-3.141592653589793, 3.141592653589793};
  // With heading_command, the share of draws in heading mode; the others keep their drawn yaw rate (walk-these-ways'
  // mode), so that a policy trained for straight paths still learns to turn on command.
  double heading_probability = 1.0;
};

struct LocomotionCommand {
  VelocityCommand velocity;
  policies::GaitCommand gait;  // body_height_m absolute [m]
  std::optional<double> heading_rad;  // with heading_command
};

// One draw: each field uniform in its range (a range with lo == hi gives that value), in a fixed order (vx, vy, yaw
// rate, gait, frequency, stance ratio, body height, swing height, then the heading with heading_command, then with
// heading_probability < 1 the draw that keeps it) so that a seed gives the same commands everywhere.
LocomotionCommand SampleCommand(const CommandRanges& ranges, Rng* rng);

// True at the control steps where a new command is drawn within an episode: every resample_interval_s (step 0 is the
// episode's start, drawn by the caller at reset).
bool IsResampleStep(int control_step, double control_dt_s, double resample_interval_s);

}  // namespace locobench::train
