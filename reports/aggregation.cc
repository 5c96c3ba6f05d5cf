#include "reports/aggregation.h"

#include <map>
#include <set>
#include <tuple>

#include "common/error.h"

namespace locobench::reports {

std::vector<AggregateRow> BuildAggregates(const std::vector<EpisodeRow>& episodes) {
  std::map<AggregateKey, std::vector<const EpisodeRow*>> groups;
  for (const EpisodeRow& e : episodes) {
    groups[AggregateKey{e.robot, e.policy, e.terrain_type, e.difficulty, e.command.name}].push_back(&e);
  }
  std::vector<AggregateRow> rows;
  for (const auto& [key, members] : groups) {
    AggregateRow row;
    row.key = key;
    row.n_episodes = static_cast<int>(members.size());
    for (EpisodeStatus s : {EpisodeStatus::kCompleted, EpisodeStatus::kFell, EpisodeStatus::kDiverged,
                            EpisodeStatus::kError}) {
      row.status_counts[std::string(ToString(s))] = 0;
    }
    std::vector<const metrics::MetricMap*> scored;
    int successes = 0;
    for (const EpisodeRow* e : members) {
      ++row.status_counts[std::string(ToString(e->status))];
      if (e->status == EpisodeStatus::kError) continue;
      scored.push_back(&e->metrics);
      const auto it = e->metrics.find("success");
      if (it != e->metrics.end() && it->second.value && *it->second.value >= 0.5) ++successes;
    }
    row.success_rate = metrics::MakeSuccessRate(successes, static_cast<int>(scored.size()));
    row.metrics = metrics::SummarizeMetricMaps(scored);
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<ThresholdRow> BuildThresholds(const std::vector<AggregateRow>& aggregates, double level) {
  using CurveKey = std::tuple<std::string, std::string, std::string, std::string>;
  std::map<CurveKey, std::vector<metrics::SuccessPoint>> curves;
  for (const AggregateRow& a : aggregates) {
    curves[{a.key.robot, a.key.policy, a.key.terrain_type, a.key.command}].push_back(
        {a.key.difficulty, a.success_rate.successes, a.success_rate.n});
  }
  std::vector<ThresholdRow> rows;
  for (const auto& [key, points] : curves) {
    // One difficulty is a point, not a curve: there is nothing to interpolate.
    std::set<double> levels;
    for (const metrics::SuccessPoint& p : points) levels.insert(p.difficulty);
    if (levels.size() < 2) continue;
    ThresholdRow t;
    std::tie(t.robot, t.policy, t.terrain_type, t.command) = key;
    t.threshold = metrics::SuccessThreshold(points, level);
    rows.push_back(std::move(t));
  }
  return rows;
}

void FillAggregatesAndThresholds(Results* results) {
  LOCO_DEMAND(results != nullptr, "FillAggregatesAndThresholds: null results");
  results->aggregates = BuildAggregates(results->episodes);
  results->thresholds = BuildThresholds(results->aggregates);
}

}  // namespace locobench::reports
