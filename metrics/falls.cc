#include "metrics/falls.h"

#include <cmath>

#include "metrics/progress.h"

namespace locobench::metrics {

bool IsFall(Termination termination) {
  return termination == Termination::kContact || termination == Termination::kTilt ||
         termination == Termination::kBaseHeight;
}

MetricValue TimeToFallS(const EpisodeRecord& record) {
  if (IsFall(record.termination)) {
    if (!std::isfinite(record.termination_time_s)) return MetricValue::Missing("fall without a termination time");
    return MetricValue::Of(record.termination_time_s);
  }
  switch (record.termination) {
    case Termination::kDiverged: return MetricValue::Missing("diverged");
    case Termination::kError: return MetricValue::Missing("error");
    case Termination::kLeftTerrain:
      return MetricValue::Missing("left the terrain");
    default: return MetricValue::Missing("no fall");
  }
}

MetricValue Fell(const EpisodeRecord& record) {
  if (record.termination == Termination::kDiverged) return MetricValue::Missing("diverged");
  if (record.termination == Termination::kError) return MetricValue::Missing("error");
  if (record.termination == Termination::kLeftTerrain) return MetricValue::Missing("left the terrain");
  return MetricValue::Of(IsFall(record.termination) ? 1.0 : 0.0);
}

MetricValue Success(const EpisodeRecord& record) {
  if (record.termination == Termination::kLeftTerrain) return MetricValue::Missing("left the terrain");
  if (record.termination != Termination::kNone) return MetricValue::Of(0.0);
  if (record.goal_yaw_rad) {
    if (record.samples.empty()) return MetricValue::Of(0.0);
    const Eigen::Vector2d heading(std::cos(*record.goal_yaw_rad), std::sin(*record.goal_yaw_rad));
    const Eigen::Vector2d travelled = record.samples.back().state.p_WB.head<2>() - record.start_xy_m;
    return MetricValue::Of(travelled.dot(heading) >= record.goal_distance_m ? 1.0 : 0.0);
  }
  const MetricValue progress = ProgressRatio(record);
  if (!progress.has_value()) return MetricValue::Of(1.0);  // no commanded translation: surviving is success
  return MetricValue::Of(*progress.value >= kSuccessMinProgressRatio ? 1.0 : 0.0);
}

}  // namespace locobench::metrics
