#include "reports/aggregation.h"

#include <algorithm>
#include <map>
#include <set>

#include "common/error.h"

namespace locobench::reports {

std::vector<AggregateRow> BuildAggregates(const std::vector<EpisodeRow>& episodes) {
  std::map<AggregateKey, std::vector<const EpisodeRow*>> groups;
  for (const EpisodeRow& e : episodes) {
    groups[AggregateKey{e.robot, e.policy, e.terrain_type, e.difficulty, e.sweep, e.command.name}].push_back(&e);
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
    row.identical_across_seeds =
        members.size() >= 2 && scored.size() == members.size() &&
        std::all_of(scored.begin() + 1, scored.end(), [&](const metrics::MetricMap* m) {
          return std::equal(
              m->begin(), m->end(), scored.front()->begin(), scored.front()->end(), [](const auto& a, const auto& b) {
                return a.first == b.first && a.second.value == b.second.value && a.second.status == b.second.status;
              });
        });
    row.metrics = metrics::SummarizeMetricMaps(scored);
    rows.push_back(std::move(row));
  }
  return rows;
}

CurveKey CurveOf(const AggregateKey& key) {
  if (key.sweep.empty()) return {key.robot, key.policy, key.terrain_type, key.command};
  return {key.robot, key.policy, key.terrain_type, key.command, key.sweep.parameter, key.difficulty};
}

CurveKey CurveOf(const ThresholdRow& row) {
  return {row.robot, row.policy, row.terrain_type, row.command, row.axis, row.at_difficulty};
}

double AxisValue(const AggregateKey& key) { return key.sweep.empty() ? key.difficulty : key.sweep.value; }

bool HarderWhenLower(const std::string& axis) { return axis == "friction" || axis == "motor_strength"; }

metrics::Threshold NegateThreshold(const metrics::Threshold& threshold) {
  const auto negate = [](const std::optional<double>& v) { return v ? std::optional<double>(-*v) : std::nullopt; };
  metrics::Threshold out = threshold;
  out.difficulty = negate(threshold.difficulty);
  out.lower = negate(threshold.upper);
  out.upper = negate(threshold.lower);
  return out;
}

std::map<CurveKey, std::vector<const AggregateRow*>> Curves(const std::vector<AggregateRow>& aggregates) {
  std::map<CurveKey, std::vector<const AggregateRow*>> curves;
  for (const AggregateRow& a : aggregates) curves[CurveOf(a.key)].push_back(&a);
  for (auto& [key, rows] : curves) {
    std::stable_sort(rows.begin(), rows.end(), [](const AggregateRow* x, const AggregateRow* y) {
      return AxisValue(x->key) < AxisValue(y->key);
    });
  }
  return curves;
}

std::vector<std::string> SweptParams(const std::vector<AggregateRow>& aggregates, const std::string& terrain_type) {
  std::vector<std::string> names;
  std::map<std::string, double> first;
  std::set<std::string> varying;
  for (const AggregateRow& a : aggregates) {
    if (a.key.terrain_type != terrain_type || !a.key.sweep.empty()) continue;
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
    if (a.key.terrain_type != terrain_type || !a.key.sweep.empty()) continue;
    for (const auto& [n, v] : a.terrain_params) {
      if (n == name) values[a.key.difficulty] = v;
    }
  }
  return values;
}

std::optional<double> ParamAt(const std::map<double, double>& by_difficulty, const std::optional<double>& d) {
  if (!d || by_difficulty.empty()) return std::nullopt;
  auto hi = by_difficulty.lower_bound(*d);
  if (hi == by_difficulty.end()) return std::prev(hi)->second;
  if (hi == by_difficulty.begin() || hi->first == *d) return hi->second;
  const auto lo = std::prev(hi);
  return lo->second + (*d - lo->first) / (hi->first - lo->first) * (hi->second - lo->second);
}

std::vector<ThresholdRow> BuildThresholds(const std::vector<AggregateRow>& aggregates, double level) {
  std::vector<ThresholdRow> rows;
  for (const auto& [key, curve] : Curves(aggregates)) {
    // One point is not a curve: there is nothing to interpolate.
    const bool flip = HarderWhenLower(key.axis);
    std::vector<metrics::SuccessPoint> points;
    std::set<double> xs;
    for (const AggregateRow* a : curve) {
      const double x = flip ? -AxisValue(a->key) : AxisValue(a->key);
      points.push_back({x, a->success_rate.successes, a->success_rate.n});
      xs.insert(x);
    }
    if (xs.size() < 2) continue;
    ThresholdRow t;
    AssignCurve(key, &t);
    t.threshold = metrics::SuccessThreshold(points, level);
    if (flip) t.threshold = NegateThreshold(t.threshold);
    if (t.axis != "difficulty") {
      t.params.push_back({t.axis, t.threshold.difficulty, t.threshold.lower, t.threshold.upper});
    } else {
      for (const std::string& name : SweptParams(aggregates, t.terrain_type)) {
        const std::map<double, double> values = ParamByDifficulty(aggregates, t.terrain_type, name);
        t.params.push_back({name, ParamAt(values, t.threshold.difficulty), ParamAt(values, t.threshold.lower),
                            ParamAt(values, t.threshold.upper)});
      }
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
