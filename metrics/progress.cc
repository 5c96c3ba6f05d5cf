#include "metrics/progress.h"

#include <algorithm>
#include <cmath>

#include "metrics/base_frames.h"

namespace locobench::metrics {

MetricValue DistanceM(const EpisodeRecord& record) {
  if (record.samples.empty()) return MetricValue::Missing("no samples");
  const Eigen::Vector3d d = record.samples.back().state.p_WB - record.samples.front().state.p_WB;
  return MetricValue::Of(std::hypot(d.x(), d.y()));
}

double CommandedDistanceM(const EpisodeRecord& record) {
  if (record.samples.empty()) return 0.0;
  double d_m = 0.0;
  for (const EpisodeSample& s : record.samples) d_m += std::hypot(s.command.vx_mps, s.command.vy_mps) * record.control_dt_s;
  const EpisodeSample& last = record.samples.back();
  const double remaining_s = std::max(0.0, record.episode_length_s - last.state.time_s);
  d_m += std::hypot(last.command.vx_mps, last.command.vy_mps) * remaining_s;
  return d_m;
}

MetricValue ProgressRatio(const EpisodeRecord& record) {
  const double commanded_m = CommandedDistanceM(record);
  if (commanded_m < 1e-6) return MetricValue::Missing("no commanded translation");
  double achieved_m = 0.0;
  for (size_t i = 1; i < record.samples.size(); ++i) {
    const EpisodeSample& s = record.samples[i];
    const Eigen::Vector3d c_Y(s.command.vx_mps, s.command.vy_mps, 0.0);
    const double c_norm = c_Y.norm();
    if (c_norm < 1e-12) continue;
    const Eigen::Vector3d c_hat_W = R_WY(s.state) * (c_Y / c_norm);
    const Eigen::Vector3d dp_W = s.state.p_WB - record.samples[i - 1].state.p_WB;
    achieved_m += dp_W.x() * c_hat_W.x() + dp_W.y() * c_hat_W.y();
  }
  return MetricValue::Of(achieved_m / commanded_m);
}

}  // namespace locobench::metrics
