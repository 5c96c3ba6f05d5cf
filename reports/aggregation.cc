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
    row.terrain_params = members.front()->terrain_params;
    row.n_episodes = static_cast<int>(members.size());
    for (EpisodeStatus s : kEpisodeStatuses) row.status_counts[std::string(ToString(s))] = 0;
    // An episode that left its tile ran until then: its metrics count, its success does not.
    std::vector<const metrics::MetricMap*> scored;
    int successes = 0, scored_for_success = 0;
    for (const EpisodeRow* e : members) {
      ++row.status_counts[std::string(ToString(e->status))];
      if (e->status == EpisodeStatus::kError) continue;
      scored.push_back(&e->metrics);
      if (!IsScoredForSuccess(e->status)) continue;
      ++scored_for_success;
      const auto it = e->metrics.find("success");
      if (it != e->metrics.end() && it->second.value && *it->second.value >= 0.5) ++successes;
    }
    row.success_rate = metrics::MakeSuccessRate(successes, scored_for_success);
    row.metrics = metrics::SummarizeMetricMaps(scored);
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<std::string> SweptParams(const std::vector<AggregateRow>& aggregates, const std::string& terrain_type) {
  std::vector<std::string> names;
  std::map<std::string, double> first;
  std::set<std::string> varying;
  for (const AggregateRow& a : aggregates) {
    if (a.key.terrain_type != terrain_type) continue;
    for (const auto& [name, value] : a.terrain_params) {
      const auto [it, inserted] = first.emplace(name, value);
      if (inserted) names.push_back(name);
      if (it->second != value) varying.insert(name);
    }
  }
  std::erase_if(names, [&](const std::string& n) { return !varying.count(n); });
  return names;
}

std::map<double, double> ParamByDifficulty(const std::vector<AggregateRow>& aggregates, const std::string& terrain_type,
                                           const std::string& name) {
  std::map<double, double> values;
  for (const AggregateRow& a : aggregates) {
    if (a.key.terrain_type != terrain_type) continue;
    for (const auto& [n, v] : a.terrain_params) {
      if (n == name) values[a.key.difficulty] = v;
    }
  }
  return values;
}

namespace {

// Linear interpolation of a parameter's values at the curve's difficulties, at difficulty d (inside their range).
std::optional<double> ParamAt(const std::map<double, double>& by_difficulty, const std::optional<double>& d) {
  if (!d || by_difficulty.empty()) return std::nullopt;
  auto hi = by_difficulty.lower_bound(*d);
  if (hi == by_difficulty.end()) return std::prev(hi)->second;
  if (hi == by_difficulty.begin() || hi->first == *d) return hi->second;
  const auto lo = std::prev(hi);
  return lo->second + (*d - lo->first) / (hi->first - lo->first) * (hi->second - lo->second);
}

}  // namespace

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
    for (const std::string& name : SweptParams(aggregates, t.terrain_type)) {
      const std::map<double, double> values = ParamByDifficulty(aggregates, t.terrain_type, name);
      t.params.push_back({name, ParamAt(values, t.threshold.difficulty), ParamAt(values, t.threshold.lower),
                          ParamAt(values, t.threshold.upper)});
    }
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
