#include "metrics/tracking.h"

#include <algorithm>
#include <cmath>

#include "metrics/base_frames.h"
#include "metrics/settle_window.h"

namespace locobench::metrics {
namespace {

// Sums over the samples for which include(i) holds.
template <typename Include>
TrackingErrors Accumulate(const EpisodeRecord& record, const std::vector<bool>& steady, Include include) {
  double sum_lin = 0.0, sum_lin2 = 0.0, sum_yaw = 0.0, sum_yaw2 = 0.0;
  int n = 0;
  for (size_t i = 0; i < record.samples.size(); ++i) {
    if (!steady[i] || !include(i)) continue;
    const EpisodeSample& s = record.samples[i];
    const Eigen::Vector3d v_Y = BaseVelocityInYawFrame(s.state);
    const double e_lin = std::hypot(s.command.vx_mps - v_Y.x(), s.command.vy_mps - v_Y.y());
    const double e_yaw = std::abs(s.command.yaw_rate_radps - BaseYawRate(s.state));
    sum_lin += e_lin;
    sum_lin2 += e_lin * e_lin;
    sum_yaw += e_yaw;
    sum_yaw2 += e_yaw * e_yaw;
    ++n;
  }
  TrackingErrors out;
  out.n_samples = n;
  if (n == 0) {
    const MetricValue none = MetricValue::Missing("no steady samples");
    out.lin_vel_error_mps = out.lin_vel_error_rms_mps = out.yaw_rate_error_radps = out.yaw_rate_error_rms_radps = none;
    return out;
  }
  out.lin_vel_error_mps = MetricValue::Of(sum_lin / n);
  out.lin_vel_error_rms_mps = MetricValue::Of(std::sqrt(sum_lin2 / n));
  out.yaw_rate_error_radps = MetricValue::Of(sum_yaw / n);
  out.yaw_rate_error_rms_radps = MetricValue::Of(std::sqrt(sum_yaw2 / n));
  return out;
}

}  // namespace

TrackingErrors ComputeTracking(const EpisodeRecord& record) {
  return Accumulate(record, SteadySampleMask(record), [](size_t) { return true; });
}

std::vector<TrackingErrors> ComputeTrackingPerSegment(const EpisodeRecord& record) {
  int max_segment = -1;
  for (const EpisodeSample& s : record.samples) max_segment = std::max(max_segment, s.command_segment);
  const std::vector<bool> steady = SteadySampleMask(record);
  std::vector<TrackingErrors> out;
  for (int k = 0; k <= max_segment; ++k) {
    out.push_back(Accumulate(record, steady, [&](size_t i) { return record.samples[i].command_segment == k; }));
  }
  return out;
}

}  // namespace locobench::metrics
