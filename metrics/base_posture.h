// Base attitude and height, over the N steady samples (settle_window.h):
//   base_roll_pitch_rms_rad = sqrt((1/N) Σ_i (roll_i² + pitch_i²))                                  [rad]
//     roll and pitch of base_frames.h; for small angles this is the RMS tilt of the base from upright.
//   base_height_error_m = sqrt((1/N) Σ_i (z_WB,i − terrain_height_under_base_m,i − h_nominal)²)    [m]
//     RMS deviation of the base height over the terrain under it from EpisodeRecord::nominal_base_height_m.
//     h_nominal ≤ 0 (unknown): missing, "nominal base height unknown".
#pragma once

#include "metrics/episode_record.h"
#include "metrics/metric_value.h"

namespace locobench::metrics {

MetricValue BaseRollPitchRmsRad(const EpisodeRecord& record);
MetricValue BaseHeightErrorM(const EpisodeRecord& record);

}  // namespace locobench::metrics
