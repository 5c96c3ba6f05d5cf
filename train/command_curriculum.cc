#include "train/command_curriculum.h"

#include <algorithm>

namespace locobench::train {

Range NextVxRange(const Range& vx_mps, double tracking_fraction, const CommandCurriculumConfig& config) {
  if (!config.enabled || !(tracking_fraction > config.reward_fraction)) return vx_mps;
  return {std::clamp(vx_mps.lo - config.step_mps, std::min(config.vx_limits_mps.lo, 0.0), 0.0),
          std::clamp(vx_mps.hi + config.step_mps, 0.0, std::max(config.vx_limits_mps.hi, 0.0))};
}

}  // namespace locobench::train
