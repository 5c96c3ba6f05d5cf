#include "metrics/energy.h"

#include <cmath>

#include "metrics/settle_window.h"

namespace locobench::metrics {

MetricValue MechPowerW(const EpisodeRecord& record) {
  const std::vector<bool> steady = SteadySampleMask(record);
  double sum_w = 0.0;
  int n = 0;
  for (size_t i = 0; i < record.samples.size(); ++i) {
    if (!steady[i]) continue;
    const robots::RobotState& st = record.samples[i].state;
    if (st.tau.size() != st.qd.size()) return MetricValue::Missing("tau and qd sizes differ");
    sum_w += (st.tau.array() * st.qd.array()).abs().sum();
    ++n;
  }
  if (n == 0) return MetricValue::Missing("no steady samples");
  return MetricValue::Of(sum_w / n);
}

MetricValue CostOfTransport(const EpisodeRecord& record) {
  const MetricValue power = MechPowerW(record);
  if (!power.has_value()) return power;
  if (!(record.total_mass_kg > 0.0)) return MetricValue::Missing("total mass unknown");
  const std::vector<bool> steady = SteadySampleMask(record);
  double sum_mps = 0.0;
  int n = 0;
  for (size_t i = 0; i < record.samples.size(); ++i) {
    if (!steady[i]) continue;
    const Eigen::Vector3d& v = record.samples[i].state.v_WB_W;
    sum_mps += std::hypot(v.x(), v.y());
    ++n;
  }
  const double speed_mps = sum_mps / n;  // n > 0: MechPowerW had steady samples
  if (speed_mps < kCotMinSpeedMps) return MetricValue::Missing("robot (nearly) stationary");
  return MetricValue::Of(*power.value / (record.total_mass_kg * record.gravity_mps2 * speed_mps));
}

}  // namespace locobench::metrics
