// The leaderboard: the comparison table a benchmark run is read by (summary.md's and report.html's first section,
// results.json's "leaderboard", compare's table of two runs; docs/results.md "leaderboard").
//
// Rows: robot × policy × variant (a sweep point of an episode parameter such as push_velocity_mps: the nightly's
// "with pushes"; none outside sweeps). Columns: the suite's terrains (results' terrain labels). A cell pools the
// row's episodes on that terrain over the suite's commands and answers "how hard a terrain does it get over":
//   - at two or more difficulties, where success falls through 50 % and 90 % (metrics::SuccessThreshold on the
//     pooled success curve along difficulty, with its Wilson-bound interval), in the terrain's physical parameters
//     (the ones that change with difficulty: step_height_m for stairs, slope, noise_amplitude_m), interpolated
//     linearly between the tested difficulties as results.json's thresholds are;
//   - at one difficulty, the success rate there (with the parameters' values);
//   - and its falls: episodes that fell, of those run.
// Each row also gives its flat tracking error: lin_vel_error_mps over the row's episodes on flat ground (terrains with
// no parameters), with its 95 % t-interval.
// A pure function of the episodes (results.json's "leaderboard" is written from them, never read back).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "metrics/aggregate.h"
#include "metrics/threshold.h"
#include "reports/results_model.h"

namespace locobench::reports {

inline constexpr double kLeaderboardLevels[] = {0.5, 0.9};

struct LeaderboardThreshold {
  metrics::Threshold threshold;               // on the difficulty axis
  metrics::AxisBounds bounds;                 // the same as numbers, ends beyond the tested range conservative
  std::vector<SweptParamAtThreshold> params;  // the same in the cell's physical parameters
};

struct LeaderboardCell {
  std::string terrain;  // the terrain label
  int n_episodes = 0;
  int falls = 0;                     // status "fell"
  metrics::SuccessRate success;      // pooled over the cell's difficulties and commands
  std::vector<double> difficulties;  // tested, ascending
  // The physical parameters that change with difficulty (none at one difficulty), at the easiest and the hardest;
  // the one with the most distinct values first (the one tables show), then by name. thresholds' params likewise.
  TerrainParams params_at_easiest, params_at_hardest;
  std::vector<LeaderboardThreshold> thresholds;  // one per kLeaderboardLevels; none below two scored difficulties
};

struct LeaderboardRow {
  std::string robot, policy;
  SweepPoint variant;                                   // empty outside episode-parameter sweeps
  std::optional<metrics::MetricSummary> flat_tracking;  // lin_vel_error_mps on flat ground; none without flat
  std::vector<LeaderboardCell> cells;                   // in the leaderboard's terrain order; missing cells absent
};

struct Leaderboard {
  std::vector<std::string> terrains;  // columns, in the order the episodes first name them
  std::vector<LeaderboardRow> rows;   // robot, then policy and variant, in the episodes' first-seen order
  const LeaderboardCell* Cell(const LeaderboardRow& row, const std::string& terrain) const;
};

Leaderboard BuildLeaderboard(const std::vector<EpisodeRow>& episodes);

// "robot / policy" with the variant ("… (push_velocity_mps 0.5)"): a row's name in tables and compare's matching.
std::string RowLabel(const LeaderboardRow& row);

}  // namespace locobench::reports
