#include "reports/leaderboard.h"

#include <algorithm>
#include <map>
#include <set>

#include "common/json_fields.h"
#include "reports/aggregation.h"

namespace locobench::reports {
namespace {

struct RowKey {
  std::string robot, policy;
  SweepPoint variant;
  auto operator<=>(const RowKey&) const = default;
};

// The cell's parameters that change with difficulty, each by difficulty: the one with the most distinct values first
// (stepping stones' stone_size_m before its two-valued stone_gap_m), then by name.
using ParamCurves = std::vector<std::pair<std::string, std::map<double, double>>>;
ParamCurves VaryingParams(const std::vector<const AggregateRow*>& points) {
  std::map<std::string, std::map<double, double>> by_name;
  for (const AggregateRow* a : points) {
    for (const auto& [name, value] : a->terrain_params) by_name[name][a->key.difficulty] = value;
  }
  const auto distinct = [](const std::map<double, double>& values) {
    std::set<double> v;
    for (const auto& [d, x] : values) v.insert(x);
    return v.size();
  };
  ParamCurves out;
  for (auto& [name, values] : by_name) {
    if (distinct(values) > 1) out.emplace_back(name, std::move(values));
  }
  std::stable_sort(out.begin(), out.end(),
                   [&](const auto& a, const auto& b) { return distinct(a.second) > distinct(b.second); });
  return out;
}

TerrainParams ParamsAt(const ParamCurves& varying, double difficulty) {
  TerrainParams out;
  for (const auto& [name, values] : varying) {
    if (const auto it = values.find(difficulty); it != values.end()) out.emplace_back(name, it->second);
  }
  return out;
}

// One cell from its pooled aggregates (one per difficulty, ascending).
LeaderboardCell MakeCell(const std::string& terrain, const std::vector<const AggregateRow*>& points) {
  LeaderboardCell cell;
  cell.terrain = terrain;
  int successes = 0, scored = 0;
  std::vector<metrics::SuccessPoint> curve;
  for (const AggregateRow* a : points) {
    cell.n_episodes += a->n_episodes;
    cell.falls += a->status_counts.count("fell") ? a->status_counts.at("fell") : 0;
    successes += a->success_rate.successes;
    scored += a->success_rate.n;
    cell.difficulties.push_back(a->key.difficulty);
    curve.push_back({a->key.difficulty, a->success_rate.successes, a->success_rate.n});
  }
  cell.success = metrics::MakeSuccessRate(successes, scored);
  const auto varying = VaryingParams(points);
  cell.params_at_easiest = ParamsAt(varying, cell.difficulties.front());
  cell.params_at_hardest = ParamsAt(varying, cell.difficulties.back());
  // A curve needs two points with episodes scored for success (all-error points say nothing).
  std::erase_if(curve, [](const metrics::SuccessPoint& p) { return p.n == 0; });
  if (curve.size() < 2) return cell;
  for (const double level : kLeaderboardLevels) {
    LeaderboardThreshold t;
    t.threshold = metrics::SuccessThreshold(curve, level);
    t.bounds = metrics::BoundOnAxis(t.threshold, curve.front().difficulty, curve.back().difficulty, curve.front());
    for (const auto& [name, values] : varying) {
      t.params.push_back({name, ParamAt(values, t.threshold.difficulty), ParamAt(values, t.threshold.lower),
                          ParamAt(values, t.threshold.upper)});
    }
    cell.thresholds.push_back(std::move(t));
  }
  return cell;
}

}  // namespace

const LeaderboardCell* Leaderboard::Cell(const LeaderboardRow& row, const std::string& terrain) const {
  for (const LeaderboardCell& c : row.cells) {
    if (c.terrain == terrain) return &c;
  }
  return nullptr;
}

std::string RowLabel(const LeaderboardRow& row) {
  std::string label = row.robot + " / " + row.policy;
  if (!row.variant.empty()) label += " (" + row.variant.parameter + " " + FormatNumber(row.variant.value) + ")";
  return label;
}

Leaderboard BuildLeaderboard(const std::vector<EpisodeRow>& episodes) {
  Leaderboard board;
  std::vector<RowKey> row_order;
  std::set<RowKey> seen_rows;
  std::set<std::string> seen_terrains;
  // Pooled over commands: the same episodes with one command name, aggregated per difficulty.
  std::vector<EpisodeRow> pooled;
  pooled.reserve(episodes.size());
  // Per row, the metrics of its episodes on flat ground (terrains without parameters), errors left out.
  std::map<RowKey, std::vector<const metrics::MetricMap*>> flat;
  for (const EpisodeRow& e : episodes) {
    const RowKey key{e.robot, e.policy, e.sweep};
    if (seen_rows.insert(key).second) row_order.push_back(key);
    if (seen_terrains.insert(e.terrain_type).second) board.terrains.push_back(e.terrain_type);
    if (e.terrain_params.empty() && e.status != EpisodeStatus::kError) flat[key].push_back(&e.metrics);
    EpisodeRow copy = e;
    copy.command = {};
    pooled.push_back(std::move(copy));
  }
  std::map<RowKey, std::map<std::string, std::vector<const AggregateRow*>>> cells;  // row → terrain → points
  const std::vector<AggregateRow> aggregates = BuildAggregates(pooled);
  for (const AggregateRow& a : aggregates) {
    cells[RowKey{a.key.robot, a.key.policy, a.key.sweep}][a.key.terrain_type].push_back(&a);
  }
  for (const RowKey& key : row_order) {
    LeaderboardRow row;
    row.robot = key.robot;
    row.policy = key.policy;
    row.variant = key.variant;
    for (const std::string& terrain : board.terrains) {
      const auto it = cells[key].find(terrain);
      if (it == cells[key].end()) continue;
      row.cells.push_back(MakeCell(terrain, it->second));  // aggregates are in key order: difficulty ascending
    }
    // Summaries clamped to the metric's range, as the aggregates' are.
    const auto summaries = metrics::SummarizeMetricMaps(flat[key]);
    if (const auto it = summaries.find("lin_vel_error_mps"); it != summaries.end()) row.flat_tracking = it->second;
    board.rows.push_back(std::move(row));
  }
  return board;
}

}  // namespace locobench::reports
