// Comparing two sets of episodes (`locobench compare`, docs/compare.md): A the baseline, B the candidate, paired
// episode by episode, so that seed-to-seed spread cancels and only the change is tested.
//
// Pairing. Two results (`compare A B`): episodes with the same id (robot/policy/terrain@difficulty/command/seed), which
// the runner seeds alike. Two policies (`--policy P --policy Q`): an episode of P and one of Q with the same robot,
// terrain, difficulty, command and seed, which the runner seeds alike too (bench/suite.cc leaves the policy out of the
// episode seed). Pairs fall into cells (robot × policy × terrain × difficulty × command, the aggregate cells); in the
// two-policy case the cell's policy reads "P vs Q". Episodes without a partner are listed, never tested.
//
// Statuses. A pair is scored when both episodes are scored for success (IsScoredForSuccess: completed, fell,
// diverged; diverged is a failure, as in the aggregates). An `error` episode is a harness failure that says nothing
// about the policy: its pair is left out and counted, and the gate (gate_rules.h) fails the cell. A pair with a
// `left_terrain` episode (the tile was too small: neither a fall nor a success) is left out of every test and counted
// as unscored; its metrics cover a shorter walk than its partner's.
//
// Per cell, over the scored pairs:
//   success: success = the episode's "success" metric ≥ 0.5 (as the aggregates count it); rates of A and B, drop =
//     rate_A − rate_B, and the exact McNemar p-value of the discordant pairs (metrics/statistics.h).
//   each metric: the pairs where both have a value; mean_A, mean_B, and the mean of the differences d = B − A with
//     its 95 % Student-t interval (the paired t-interval: MeanInterval95 of the d's; for a metric bounded to
//     [lo, hi] by its MetricRange, cut to ±(hi − lo), the values a difference can take). "better"/"worse" when the
//     interval excludes 0 and the metric has a direction (metrics::Better), "changed" when it has none, "same" when
//     the interval contains 0, "n/a" with fewer than two pairs.
// Thresholds: per robot × policy × terrain × command curve, the 50 % success threshold of each side recomputed from
// the scored pairs only (both curves from the same seeds), compared through their intervals (ThresholdComparison).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "metrics/metric_registry.h"
#include "metrics/threshold.h"
#include "reports/leaderboard.h"
#include "reports/results_model.h"

namespace locobench::reports {

// One side of a comparison: the episodes and how to name them.
struct CompareSide {
  std::string label;  // the results path, shown in reports
  const std::vector<EpisodeRow>* episodes = nullptr;
  std::string policy;  // two-policy comparisons: only this policy's episodes; "" = every episode
};

struct SuccessComparison {
  int n = 0;  // scored pairs
  int successes_a = 0, successes_b = 0;
  int a_only = 0;                              // pairs where A succeeded and B did not (McNemar's b)
  int b_only = 0;                              // … and the other way (c)
  std::optional<double> rate_a, rate_b, drop;  // drop = rate_a − rate_b; missing when n = 0
  double p_value = 1.0;                        // exact two-sided McNemar
};

struct MetricComparison {
  std::string metric;
  metrics::Better better = metrics::Better::kNeither;
  int n = 0;                                              // scored pairs where both episodes have a value
  std::optional<double> mean_a, mean_b, mean_difference;  // difference: B − A
  std::optional<double> ci_low, ci_high;                  // 95 % paired t-interval of the difference; n ≥ 2
  std::string verdict;                                    // "better", "worse", "changed", "same", "n/a"
};

struct CellComparison {
  AggregateKey key;
  int pairs = 0;     // matched pairs, every status
  int errors_a = 0;  // paired episodes with status error on each side (their pairs are left out)
  int errors_b = 0;
  int unscored = 0;  // pairs left out for another status (see above)
  SuccessComparison success;
  std::vector<MetricComparison> metrics;  // in the order asked for
};

// A threshold's point and interval as numbers, with the ends beyond the tested range made conservative:
// a lower end that never crossed counts as the largest tested difficulty, one already below at the easiest as −∞;
// an upper end below at the easiest counts as the smallest tested difficulty, one that never crossed as +∞. The point:
// d* when crossed, else the tested end it lies beyond.
struct ThresholdBounds {
  metrics::Threshold threshold;
  double point = 0.0, lower = 0.0, upper = 0.0;
};

// Per curve: drop = point_A − point_B (a lower bound of the drop when a point lies beyond the tested range), and
// whether it is significant: B's interval lies wholly below A's (upper_B < lower_A).
// On a sweep axis that is harder when lower (aggregation.h HarderWhenLower: friction) the drop and its significance
// are taken on the negated axis (a positive drop is still B worse), and the bounds given back in the parameter's
// values.
struct ThresholdComparison {
  std::string robot, policy, terrain_type, command;
  std::string axis = "difficulty";  // ThresholdRow's: the curve's axis, and a sweep curve's difficulty
  double at_difficulty = 0.0;
  ThresholdBounds a, b;
  double drop = 0.0;
  bool significant = false;
  // Per terrain parameter the curve sweeps (aggregation.h SweptParams: "step_height_m"), its change per unit of
  // difficulty between the easiest and hardest tested points: drop × this is the drop in the parameter's units
  // (exact for the linear difficulty maps of every shipped terrain type). A sweep curve: {axis, 1}.
  std::vector<std::pair<std::string, double>> per_difficulty;
};

struct Comparison {
  std::string a_label, b_label;
  std::vector<CellComparison> cells;                // cells with at least one pair, in key order
  std::vector<AggregateKey> only_in_a, only_in_b;   // cells with episodes on that side but no pair
  std::vector<std::string> unpaired_a, unpaired_b;  // ids of episodes without a partner, in pairing-key order
  std::vector<ThresholdComparison> thresholds;
  // Each side's leaderboard (leaderboard.h) over its paired episodes: the same seeds on both sides.
  Leaderboard leaderboard_a, leaderboard_b;
  int pairs() const;
};

// `metric_names`: metrics to compare (registry names, "success" excluded: it is always compared). The caller checks
// the names (an unknown one simply has no values). Throws InputError when a side repeats a pairing key (an id, or in
// the two-policy case robot × terrain × difficulty × command × seed): such results cannot be paired.
Comparison CompareEpisodes(const CompareSide& a, const CompareSide& b, const std::vector<std::string>& metric_names);

// Exposed for tests: a threshold's bounds from the curve's aggregate rows (one robot × policy × terrain × command).
ThresholdBounds BoundThreshold(const metrics::Threshold& threshold, const std::vector<AggregateRow>& curve);

}  // namespace locobench::reports
