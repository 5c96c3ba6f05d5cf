// Which samples of an episode count for steady-state metrics: a sample at time t (its state.time_s) is excluded while
// t - t0 < settle_window_s, where t0 is the episode start (t = 0 s) or the latest command change at or before t
// (EpisodeRecord::command_change_times_s). Transients after a reset or a new command are then not scored as tracking
// error, as Isaac Lab's and legged_gym's evaluations skip the first seconds of each command.
#pragma once

#include <vector>

#include "metrics/episode_record.h"

namespace locobench::metrics {

// One flag per sample of record.samples: true when the sample counts (is outside every settle window).
std::vector<bool> SteadySampleMask(const EpisodeRecord& record);

// Number of true flags.
int CountSteady(const std::vector<bool>& mask);

}  // namespace locobench::metrics
