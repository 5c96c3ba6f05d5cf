// From episode rows to the aggregate and threshold tables of results.json.
//
// Aggregates: episodes grouped by AggregateKey (robot × policy × terrain type × difficulty × command name), rows in
// key order. Episodes with status "error" (a harness failure: bad policy file, exception) are counted in n_episodes
// and status_counts but left out of the metric summaries and of the success rate: they say nothing about the policy.
// Diverged episodes count as failures (their "success" metric is 0).
// Thresholds: aggregates grouped by robot × policy × terrain type × command; the success-rate curve over difficulty
// goes to metrics::SuccessThreshold (level 0.5 unless given). Curves with fewer than two difficulties get no row.
#pragma once

#include <vector>

#include "reports/results_model.h"

namespace locobench::reports {

std::vector<AggregateRow> BuildAggregates(const std::vector<EpisodeRow>& episodes);
std::vector<ThresholdRow> BuildThresholds(const std::vector<AggregateRow>& aggregates, double level = 0.5);

// results->aggregates and results->thresholds recomputed from results->episodes.
void FillAggregatesAndThresholds(Results* results);

}  // namespace locobench::reports
