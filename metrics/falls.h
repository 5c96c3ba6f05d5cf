// Falls and success.
//
//   time_to_fall_s = EpisodeRecord::termination_time_s when the episode ended by a fall (termination kContact, kTilt
//     or kBaseHeight, robot.json rules) [s]; missing otherwise, status "no fall" (completed) or "diverged" / "error"
//     (the episode did not end by a fall, so it has no fall time).
//   fell = 1 when the episode ended by a fall, else 0 [-] (missing for diverged or error episodes).
//   success = 1 when the episode ran its full length without termination and progress_ratio ≥ 0.5 (progress.h;
//     a command without translation needs only no termination), else 0 [-] (issue 5). On a directional tile
//     (EpisodeRecord::goal_yaw_rad set) the goal replaces progress: the base must end at least goal_distance_m from
//     its start along the goal heading (a straight staircase: onto the landing). Diverged and error
//     episodes are failures (0): a benchmark that crashes the simulation has not walked.
//   An episode that left its terrain tile (Termination::kLeftTerrain) has none of the three (status "left the
//     terrain"): it ran out of ground, which says nothing about the policy; the suite's tile was too small.
#pragma once

#include "metrics/episode_record.h"
#include "metrics/metric_value.h"

namespace locobench::metrics {

// A fall is a termination by the robot's own rules, as opposed to a numerical or harness failure.
bool IsFall(Termination termination);

MetricValue TimeToFallS(const EpisodeRecord& record);
MetricValue Fell(const EpisodeRecord& record);
MetricValue Success(const EpisodeRecord& record);

// Progress needed for success [-].
inline constexpr double kSuccessMinProgressRatio = 0.5;

}  // namespace locobench::metrics
