// From episode rows to the aggregate and threshold tables of results.json.
//
// Aggregates: episodes grouped by AggregateKey (robot × policy × terrain type × difficulty × command name), rows in
// key order. Episodes with status "error" (a harness failure: bad policy file, exception) are counted in n_episodes
// and status_counts but left out of the metric summaries and of the success rate: they say nothing about the policy.
// Diverged episodes count as failures (their "success" metric is 0). Episodes that left their tile (left_terrain)
// count in the metric summaries up to where they left, not in the success rate.
// Thresholds: aggregates grouped into curves (CurveOf): robot × policy × terrain type × command along difficulty, or,
// for rows of a sweep, along the swept parameter's value at each difficulty; each success-rate curve goes to
// metrics::SuccessThreshold (level 0.5 unless given). Curves with fewer than two points get no row.
// A difficulty threshold is also given in the swept terrain parameters (SweptParams), interpolated linearly in
// difficulty; a sweep's threshold is in its parameter's unit already (params holds it under the parameter's name).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "reports/results_model.h"

namespace locobench::reports {

std::vector<AggregateRow> BuildAggregates(const std::vector<EpisodeRow>& episodes);

// The threshold curve an aggregate cell lies on, and where along it.
struct CurveKey {
  std::string robot, policy, terrain_type, command;
  std::string axis = "difficulty";  // or the cell's swept parameter
  double at_difficulty = 0.0;       // a sweep curve's difficulty; 0 on the difficulty axis
  auto operator<=>(const CurveKey&) const = default;
};
CurveKey CurveOf(const AggregateKey& key);
CurveKey CurveOf(const ThresholdRow& row);
// The curve's fields copied into a row that names one (ThresholdRow, compare's ThresholdComparison).
template <class Row>
void AssignCurve(const CurveKey& key, Row* row) {
  row->robot = key.robot;
  row->policy = key.policy;
  row->terrain_type = key.terrain_type;
  row->command = key.command;
  row->axis = key.axis;
  row->at_difficulty = key.at_difficulty;
}
double AxisValue(const AggregateKey& key);  // the difficulty, or the sweep point's value
// Whether a swept parameter makes episodes harder as it falls (friction, motor_strength): their thresholds are where
// success falls below the level as the value decreases. Every other axis gets harder as its value grows.
bool HarderWhenLower(const std::string& axis);
// A threshold on an axis that is harder when lower, from the curve's points with their values negated (the same
// crossing rule as on every other axis), back in the parameter's values: point negated, ends negated and swapped.
metrics::Threshold NegateThreshold(const metrics::Threshold& threshold);
// Aggregate rows by curve, each curve's rows in axis order.
std::map<CurveKey, std::vector<const AggregateRow*>> Curves(const std::vector<AggregateRow>& aggregates);

std::vector<ThresholdRow> BuildThresholds(const std::vector<AggregateRow>& aggregates, double level = 0.5);

// The terrain parameters that change with difficulty among the rows of one terrain type outside sweeps, by name:
// what a difficulty sweep over that terrain varies ("step_height_m" for stairs).
std::vector<std::string> SweptParams(const std::vector<AggregateRow>& aggregates, const std::string& terrain_type);
// A terrain parameter's value at each difficulty among the rows of one terrain type outside sweeps.
std::map<double, double> ParamByDifficulty(const std::vector<AggregateRow>& aggregates, const std::string& terrain_type,
                                           const std::string& name);

// Linear interpolation of a parameter's values at the tested difficulties, at difficulty d (inside their range; the
// nearest end outside it); missing without d or values.
std::optional<double> ParamAt(const std::map<double, double>& by_difficulty, const std::optional<double>& d);

// results->aggregates and results->thresholds recomputed from results->episodes.
void FillAggregatesAndThresholds(Results* results);

}  // namespace locobench::reports
