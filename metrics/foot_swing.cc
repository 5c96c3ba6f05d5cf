#include "metrics/foot_swing.h"

#include <algorithm>
#include <limits>

#include "common/error.h"
#include "metrics/foot_contact.h"

namespace locobench::metrics {

double FootHeightOverTerrainM(const EpisodeSample& sample, int foot) {
  const size_t f = static_cast<size_t>(foot);
  return sample.state.p_WF[f].z() - sample.terrain_height_under_foot_m[f];
}

std::vector<Swing> FindSwings(const EpisodeRecord& record, int foot) {
  LOCO_DEMAND(foot >= 0 && foot < 4, "foot index out of range");
  std::vector<Swing> swings;
  const std::vector<EpisodeSample>& s = record.samples;
  size_t i = 0;
  // Skip to the first contact: an initial airborne run (spawned in the air) has no recorded lift-off.
  while (i < s.size() && !InContact(s[i], foot)) ++i;
  while (i < s.size()) {
    while (i < s.size() && InContact(s[i], foot)) ++i;  // stance
    const size_t begin = i;
    while (i < s.size() && !InContact(s[i], foot)) ++i;  // swing
    if (i >= s.size() || begin == i) break;              // no touchdown recorded
    Swing swing;
    swing.foot = foot;
    swing.begin = begin;
    swing.end = i;
    swing.apex_m = -std::numeric_limits<double>::infinity();
    for (size_t k = begin; k < i; ++k) swing.apex_m = std::max(swing.apex_m, FootHeightOverTerrainM(s[k], foot));
    const size_t length = i - begin;
    const size_t mid_begin = begin + length / 4;
    const size_t mid_end = std::max(mid_begin + 1, begin + (3 * length + 3) / 4);
    swing.clearance_m = std::numeric_limits<double>::infinity();
    for (size_t k = mid_begin; k < mid_end; ++k) {
      swing.clearance_m = std::min(swing.clearance_m, FootHeightOverTerrainM(s[k], foot));
    }
    swings.push_back(swing);
  }
  return swings;
}

namespace {

template <typename Field>
MetricValue MeanOverSwings(const EpisodeRecord& record, int foot, Field field) {
  LOCO_DEMAND(foot == kAllFeet || (foot >= 0 && foot < 4), "foot index out of range");
  double sum = 0.0;
  int n = 0;
  for (int f = 0; f < 4; ++f) {
    if (foot != kAllFeet && f != foot) continue;
    for (const Swing& swing : FindSwings(record, f)) {
      sum += field(swing);
      ++n;
    }
  }
  if (n == 0) return MetricValue::Missing("no complete swing");
  return MetricValue::Of(sum / n);
}

}  // namespace

MetricValue SwingApexHeightM(const EpisodeRecord& record, int foot) {
  return MeanOverSwings(record, foot, [](const Swing& s) { return s.apex_m; });
}

MetricValue FootClearanceM(const EpisodeRecord& record, int foot) {
  return MeanOverSwings(record, foot, [](const Swing& s) { return s.clearance_m; });
}

}  // namespace locobench::metrics
