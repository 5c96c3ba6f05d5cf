// Distance travelled and progress along the command.
//
//   distance_m = ‖p_xy(last sample) − p_xy(first sample)‖₂ of the base origin in W  [m]
//     (net horizontal displacement, not path length: gait sway does not add to it).
//   progress_ratio = P / D  [-], where
//     P = Σ_{i≥1} (p_xy,i − p_xy,i−1) · ĉ_W,i      achieved distance along the commanded direction [m]
//     ĉ_W,i = R_WY,i (c_vx, c_vy)_i / ‖(c_vx, c_vy)_i‖   commanded direction in W, turned by the base's current yaw
//                                                      (0 when the command has no translation)
//     D = Σ_i ‖(c_vx, c_vy)_i‖ dt + ‖(c_vx, c_vy)_last‖ · max(0, T − t_last)
//       commanded distance over the requested episode length T: when an episode ends early the last command is
//       extrapolated to T, so a fall lowers progress_ratio instead of leaving it near 1.
// D < 1e-6 m (a standing or turn-in-place command) leaves progress_ratio missing: "no commanded translation".
#pragma once

#include "metrics/episode_record.h"
#include "metrics/metric_value.h"

namespace locobench::metrics {

MetricValue DistanceM(const EpisodeRecord& record);
MetricValue ProgressRatio(const EpisodeRecord& record);
// D above [m], exposed for tests and reports.
double CommandedDistanceM(const EpisodeRecord& record);

}  // namespace locobench::metrics
