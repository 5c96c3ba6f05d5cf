#include "metrics/foot_contact.h"

#include <cmath>

#include "common/error.h"
#include "metrics/settle_window.h"

namespace locobench::metrics {

MetricValue DutyFactor(const EpisodeRecord& record, int foot) {
  LOCO_DEMAND(foot == kAllFeet || (foot >= 0 && foot < 4), "foot index out of range");
  const std::vector<bool> steady = SteadySampleMask(record);
  const int n = CountSteady(steady);
  if (n == 0) return MetricValue::Missing("no steady samples");
  const int first = foot == kAllFeet ? 0 : foot;
  const int last = foot == kAllFeet ? 3 : foot;
  int in_contact = 0;
  for (size_t i = 0; i < record.samples.size(); ++i) {
    if (!steady[i]) continue;
    for (int f = first; f <= last; ++f) in_contact += InContact(record.samples[i], f) ? 1 : 0;
  }
  return MetricValue::Of(static_cast<double>(in_contact) / (static_cast<double>(n) * (last - first + 1)));
}

MetricValue FootSlipMps(const EpisodeRecord& record) {
  const std::vector<bool> steady = SteadySampleMask(record);
  double sum_mps = 0.0;
  int n = 0;
  for (size_t i = 0; i < record.samples.size(); ++i) {
    if (!steady[i]) continue;
    for (int f = 0; f < 4; ++f) {
      if (!InContact(record.samples[i], f)) continue;
      const Eigen::Vector3d& v = record.samples[i].state.v_WF[static_cast<size_t>(f)];
      sum_mps += std::hypot(v.x(), v.y());
      ++n;
    }
  }
  if (n == 0) return MetricValue::Missing("no foot contact");
  return MetricValue::Of(sum_mps / n);
}

MetricValue ContactScheduleAgreement(const EpisodeRecord& record) {
  const std::vector<bool> steady = SteadySampleMask(record);
  double sum = 0.0;
  int n = 0;
  for (size_t i = 0; i < record.samples.size(); ++i) {
    if (!steady[i]) continue;
    for (int f = 0; f < 4; ++f) {
      const double desired = record.samples[i].desired_contact[static_cast<size_t>(f)];
      if (!std::isfinite(desired)) continue;
      const double actual = InContact(record.samples[i], f) ? 1.0 : 0.0;
      sum += 1.0 - std::abs(desired - actual);
      ++n;
    }
  }
  if (n == 0) return MetricValue::Missing("no gait commanded");
  return MetricValue::Of(sum / n);
}

}  // namespace locobench::metrics
