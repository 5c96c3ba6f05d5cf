// The leaderboard (leaderboard.h) as Markdown: summary.md's and report.html's first section, and compare's table of
// two runs with each cell's change marked.
//
// One table per robot: a row per policy (and variant), the flat tracking error, then a cell per terrain:
//   swept terrains   "50 %: 0.194 [0.183, 0.205] · 90 %: 0.163 [0.14, 0.18] · falls 3/150", in the column's
//                    physical parameter (its name in the header); "≥ 0.22": success stayed at or above the level up
//                    to the hardest tested value, "< 0.06": below it already at the easiest;
//   one difficulty   "success 28/30 = 93 % [79, 98] · falls 2/30".
// compare's table gives "A → B" with a mark: ▲ better, ▼ worse when B's value lies outside A's 95 % interval (for a
// threshold, on the difficulty axis: higher is better; for the tracking error, lower is), "=" when inside it.
#pragma once

#include <string>

#include "reports/leaderboard.h"

namespace locobench::reports {

// "## Leaderboard" and its tables; "" for a board without rows.
std::string LeaderboardMarkdown(const Leaderboard& board);
// "## Leaderboard, A → B": the rows and cells both boards have; "" when they share none.
std::string LeaderboardChangeMarkdown(const Leaderboard& a, const Leaderboard& b);

// One threshold level in the cell's first parameter: "0.194 [0.183, 0.205]", "≥ 0.22", "< 0.06", "–".
std::string ThresholdText(const LeaderboardCell& cell, const LeaderboardThreshold& t);

}  // namespace locobench::reports
