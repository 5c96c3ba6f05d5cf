// From episode rows to the aggregate and threshold tables of results.json.
//
// Aggregates: episodes grouped by AggregateKey (robot × policy × terrain type × difficulty × command name), rows in
// key order. Episodes with status "error" (a harness failure: bad policy file, exception) are counted in n_episodes
// and status_counts but left out of the metric summaries and of the success rate: they say nothing about the policy.
// Diverged episodes count as failures (their "success" metric is 0). Episodes that left their tile (left_terrain)
// count in the metric summaries up to where they left, not in the success rate.
// Thresholds: aggregates grouped by robot × policy × terrain type × command; the success-rate curve over difficulty
// goes to metrics::SuccessThreshold (level 0.5 unless given). Curves with fewer than two difficulties get no row.
// The threshold is also given in the swept terrain parameters (SweptParams), interpolated linearly in difficulty.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "reports/results_model.h"

namespace locobench::reports {

std::vector<AggregateRow> BuildAggregates(const std::vector<EpisodeRow>& episodes);
std::vector<ThresholdRow> BuildThresholds(const std::vector<AggregateRow>& aggregates, double level = 0.5);

// The terrain parameters that change with difficulty among the rows of one terrain type, by name: what a
// sweep over that terrain varies ("step_height_m" for stairs).
std::vector<std::string> SweptParams(const std::vector<AggregateRow>& aggregates, const std::string& terrain_type);
// A terrain parameter's value at each difficulty among the rows of one terrain type.
std::map<double, double> ParamByDifficulty(const std::vector<AggregateRow>& aggregates, const std::string& terrain_type,
                                           const std::string& name);

// results->aggregates and results->thresholds recomputed from results->episodes.
void FillAggregatesAndThresholds(Results* results);

}  // namespace locobench::reports
