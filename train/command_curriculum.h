// legged_gym's command curriculum (legged_robot.py `update_command_curriculum`, commands.curriculum and
// max_curriculum): when the robots track the forward-speed command well — the linear-velocity tracking reward,
// averaged over the samples of one episode length, above `reward_fraction` of its maximum — the v_x range widens by
// `step_mps` at both ends, the low end clipped to [limits.lo, 0] and the high end to [0, limits.hi].
//
// legged_gym checks once per episode length of environment steps, over the episodes that just ended; here it is
// checked after each iteration over that iteration's samples (an iteration is one episode length of control steps
// by default), so a fallen robot's episode counts with the steps it ran, and the next iteration samples from the new
// range.
#pragma once

#include "train/command_sampler.h"

namespace locobench::train {

struct CommandCurriculumConfig {
  bool enabled = false;
  Range vx_limits_mps{-1.0, 1.0};  // legged_gym's ±max_curriculum
  double step_mps = 0.5;           // legged_gym's
  double reward_fraction = 0.8;    // legged_gym's
};

// The v_x range after an iteration whose mean tracking_lin_vel reward was `tracking_fraction` of its maximum (the
// term's weight): widened when above config.reward_fraction, else unchanged.
Range NextVxRange(const Range& vx_mps, double tracking_fraction, const CommandCurriculumConfig& config);

}  // namespace locobench::train
