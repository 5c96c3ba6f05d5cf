// Velocity-tracking errors (Isaac Lab envs/mdp/commands/velocity_command.py metrics).
//
// Per steady sample i (settle_window.h), with the command c_i (EpisodeRecord VelocityCommand, yaw-aligned frame Y) and
// the measured base velocity v_i in Y (base_frames.h):
//   e_lin,i = ‖(c_vx, c_vy)_i − (v_x, v_y)_i‖₂            [m/s]
//   e_yaw,i = |c_ωz,i − ω_z,i|                            [rad/s]
// and over the N steady samples:
//   lin_vel_error_mps        = (1/N) Σ e_lin,i            [m/s]
//   lin_vel_error_rms_mps    = sqrt((1/N) Σ e_lin,i²)     [m/s]
//   yaw_rate_error_radps     = (1/N) Σ e_yaw,i            [rad/s]
//   yaw_rate_error_rms_radps = sqrt((1/N) Σ e_yaw,i²)     [rad/s]
// Per command segment k the same sums over the steady samples with command_segment == k (keys ".seg<k>").
// No steady sample (the robot fell inside the settle window): missing, status "no steady samples".
#pragma once

#include <vector>

#include "metrics/episode_record.h"
#include "metrics/metric_value.h"

namespace locobench::metrics {

struct TrackingErrors {
  MetricValue lin_vel_error_mps;
  MetricValue lin_vel_error_rms_mps;
  MetricValue yaw_rate_error_radps;
  MetricValue yaw_rate_error_rms_radps;
  int n_samples = 0;  // steady samples used
};

// Over every steady sample of the episode.
TrackingErrors ComputeTracking(const EpisodeRecord& record);

// Per command segment, indexed by EpisodeSample::command_segment (0 .. max segment seen). A segment with no steady
// sample has missing values.
std::vector<TrackingErrors> ComputeTrackingPerSegment(const EpisodeRecord& record);

}  // namespace locobench::metrics
