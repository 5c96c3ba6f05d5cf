#include "metrics/base_posture.h"

#include <cmath>

#include "metrics/base_frames.h"
#include "metrics/settle_window.h"

namespace locobench::metrics {

MetricValue BaseRollPitchRmsRad(const EpisodeRecord& record) {
  const std::vector<bool> steady = SteadySampleMask(record);
  double sum_sq = 0.0;
  int n = 0;
  for (size_t i = 0; i < record.samples.size(); ++i) {
    if (!steady[i]) continue;
    const RollPitch rp = RollPitchOf(record.samples[i].state.R_WB);
    sum_sq += rp.roll_rad * rp.roll_rad + rp.pitch_rad * rp.pitch_rad;
    ++n;
  }
  if (n == 0) return MetricValue::Missing("no steady samples");
  return MetricValue::Of(std::sqrt(sum_sq / n));
}

MetricValue BaseHeightErrorM(const EpisodeRecord& record) {
  if (!(record.nominal_base_height_m > 0.0)) return MetricValue::Missing("nominal base height unknown");
  const std::vector<bool> steady = SteadySampleMask(record);
  double sum_sq = 0.0;
  int n = 0;
  for (size_t i = 0; i < record.samples.size(); ++i) {
    if (!steady[i]) continue;
    const EpisodeSample& s = record.samples[i];
    const double e_m = s.state.p_WB.z() - s.terrain_height_under_base_m - record.nominal_base_height_m;
    sum_sq += e_m * e_m;
    ++n;
  }
  if (n == 0) return MetricValue::Missing("no steady samples");
  return MetricValue::Of(std::sqrt(sum_sq / n));
}

}  // namespace locobench::metrics
