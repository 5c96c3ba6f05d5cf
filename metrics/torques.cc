#include "metrics/torques.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace locobench::metrics {

MetricValue TorquePeakNm(const EpisodeRecord& record) {
  double peak_nm = 0.0;
  bool any = false;
  for (const EpisodeSample& s : record.samples) {
    if (s.state.tau.size() == 0) continue;
    peak_nm = std::max(peak_nm, s.state.tau.cwiseAbs().maxCoeff());
    any = true;
  }
  if (!any) return MetricValue::Missing("no torques recorded");
  return MetricValue::Of(peak_nm);
}

MetricValue TorqueRmsNm(const EpisodeRecord& record) {
  double sum_sq = 0.0;
  long n = 0;
  for (const EpisodeSample& s : record.samples) {
    sum_sq += s.state.tau.squaredNorm();
    n += s.state.tau.size();
  }
  if (n == 0) return MetricValue::Missing("no torques recorded");
  return MetricValue::Of(std::sqrt(sum_sq / static_cast<double>(n)));
}

MetricValue TorqueSaturationRatio(const EpisodeRecord& record) {
  long saturated = 0, n = 0;
  for (const EpisodeSample& s : record.samples) {
    const Eigen::Index nq = std::min(s.state.tau.size(), record.effort_limit.size());
    for (Eigen::Index j = 0; j < nq; ++j) {
      const double limit_nm = record.effort_limit[j];
      if (!std::isfinite(limit_nm) || limit_nm <= 0.0) continue;
      ++n;
      if (std::abs(s.state.tau[j]) >= kTorqueSaturationFraction * limit_nm) ++saturated;
    }
  }
  if (n == 0) return MetricValue::Missing("no finite effort limits");
  return MetricValue::Of(static_cast<double>(saturated) / static_cast<double>(n));
}

MetricValue JointLimitMarginRad(const EpisodeRecord& record) {
  double margin_rad = std::numeric_limits<double>::infinity();
  for (const EpisodeSample& s : record.samples) {
    const Eigen::Index nq = std::min({s.state.q.size(), record.joint_lower.size(), record.joint_upper.size()});
    for (Eigen::Index j = 0; j < nq; ++j) {
      if (std::isfinite(record.joint_lower[j])) margin_rad = std::min(margin_rad, s.state.q[j] - record.joint_lower[j]);
      if (std::isfinite(record.joint_upper[j])) margin_rad = std::min(margin_rad, record.joint_upper[j] - s.state.q[j]);
    }
  }
  if (!std::isfinite(margin_rad)) return MetricValue::Missing("no finite joint limits");
  return MetricValue::Of(margin_rad);
}

}  // namespace locobench::metrics
