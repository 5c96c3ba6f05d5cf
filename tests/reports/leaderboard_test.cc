#include "reports/leaderboard.h"

#include <gtest/gtest.h>

#include "reports/leaderboard_markdown.h"

namespace locobench::reports {
namespace {

// A stairs episode whose riser is 0.05 + 0.18·d (the shipped map) with a constant tread, or a flat one (no params).
EpisodeRow Episode(const std::string& policy, const std::string& terrain, double difficulty, const std::string& command,
                   int seed, bool success, double lin_vel_error_mps = 0.05, SweepPoint sweep = {}) {
  EpisodeRow e;
  e.robot = "go1";
  e.policy = policy;
  e.terrain_type = terrain;
  e.difficulty = difficulty;
  if (terrain != "flat") e.terrain_params = {{"step_height_m", 0.05 + 0.18 * difficulty}, {"tread_m", 0.31}};
  e.sweep = sweep;
  e.command.name = command;
  e.seed = static_cast<std::uint64_t>(seed);
  e.id = policy + "/" + terrain + "@" + std::to_string(difficulty) + "/" + command + "/" + std::to_string(seed);
  e.status = success ? EpisodeStatus::kCompleted : EpisodeStatus::kFell;
  e.metrics["success"] = metrics::MetricValue::Of(success ? 1.0 : 0.0);
  e.metrics["lin_vel_error_mps"] = metrics::MetricValue::Of(lin_vel_error_mps);
  return e;
}

// Two commands × 10 seeds per difficulty 0, 0.5, 1 with `successes[k]` of each command's 10 succeeding.
std::vector<EpisodeRow> Stairs(const std::string& policy, std::array<int, 3> successes) {
  std::vector<EpisodeRow> out;
  const double d[] = {0.0, 0.5, 1.0};
  for (int k = 0; k < 3; ++k) {
    for (const char* command : {"forward", "turn"}) {
      for (int seed = 0; seed < 10; ++seed)
        out.push_back(Episode(policy, "stairs", d[k], command, seed, seed < successes[k]));
    }
  }
  return out;
}

TEST(Leaderboard, ThresholdsAreInThePhysicalParameterWithCommandsPooled) {
  const Leaderboard board = BuildLeaderboard(Stairs("p", {10, 5, 0}));
  ASSERT_EQ(board.rows.size(), 1u);
  ASSERT_EQ(board.rows[0].cells.size(), 1u);
  const LeaderboardCell& c = board.rows[0].cells[0];
  EXPECT_EQ(c.terrain, "stairs");
  EXPECT_EQ(c.n_episodes, 60);  // both commands
  EXPECT_EQ(c.falls, 30);
  EXPECT_EQ(c.success.successes, 30);
  EXPECT_EQ(c.difficulties, (std::vector<double>{0.0, 0.5, 1.0}));
  // Only the riser changes with difficulty: the tread is not a parameter of the sweep.
  ASSERT_EQ(c.params_at_easiest.size(), 1u);
  EXPECT_EQ(c.params_at_easiest[0].first, "step_height_m");
  EXPECT_DOUBLE_EQ(c.params_at_hardest[0].second, 0.23);
  ASSERT_EQ(c.thresholds.size(), 2u);
  // Pooled curve 1, 0.5, 0: 50 % is first passed below between d 0.5 and 1 at d 0.5 (r stays at 0.5 there);
  // 90 % between d 0 and 0.5: 0 + (1 − 0.9) / (1 − 0.5) · 0.5 = 0.1, a riser of 0.05 + 0.018.
  const LeaderboardThreshold &half = c.thresholds[0], &ninety = c.thresholds[1];
  EXPECT_EQ(half.threshold.level, 0.5);
  EXPECT_NEAR(*half.threshold.difficulty, 0.5, 1e-12);
  EXPECT_NEAR(*half.params[0].value, 0.14, 1e-12);
  EXPECT_NEAR(*ninety.threshold.difficulty, 0.1, 1e-12);
  EXPECT_NEAR(*ninety.params[0].value, 0.068, 1e-12);
  // The interval ends are the same map of the Wilson-bound crossings (n = 20 per point).
  ASSERT_TRUE(half.threshold.lower && half.threshold.upper);
  EXPECT_NEAR(*half.params[0].lower, 0.05 + 0.18 * *half.threshold.lower, 1e-12);
  EXPECT_NEAR(*half.params[0].upper, 0.05 + 0.18 * *half.threshold.upper, 1e-12);
  EXPECT_LT(*half.threshold.lower, 0.5);
  EXPECT_GT(*half.threshold.upper, 0.5);
  // The same curve through the threshold code the aggregates use.
  const metrics::Threshold direct = metrics::SuccessThreshold({{0.0, 20, 20}, {0.5, 10, 20}, {1.0, 0, 20}}, 0.5);
  EXPECT_EQ(half.threshold.lower, direct.lower);
  EXPECT_EQ(half.threshold.upper, direct.upper);
}

TEST(Leaderboard, VariantsAreRowsAndFlatGroundGivesTheTrackingError) {
  std::vector<EpisodeRow> episodes;
  for (const double push : {0.0, 0.5}) {
    for (int seed = 0; seed < 4; ++seed) {
      episodes.push_back(
          Episode("p", "flat", 0.0, "forward", seed, true, push == 0.0 ? 0.04 : 0.06 + 0.01 * seed, {"push", push}));
    }
  }
  episodes.push_back(Episode("q", "stairs", 0.5, "forward", 0, false, 0.2, {"push", 0.0}));
  const Leaderboard board = BuildLeaderboard(episodes);
  ASSERT_EQ(board.rows.size(), 3u);
  EXPECT_EQ(RowLabel(board.rows[0]), "go1 / p (push 0)");
  EXPECT_EQ(RowLabel(board.rows[1]), "go1 / p (push 0.5)");
  EXPECT_EQ(board.terrains, (std::vector<std::string>{"flat", "stairs"}));
  ASSERT_TRUE(board.rows[0].flat_tracking && board.rows[0].flat_tracking->mean);
  EXPECT_NEAR(*board.rows[0].flat_tracking->mean, 0.04, 1e-12);
  EXPECT_NEAR(*board.rows[1].flat_tracking->mean, 0.075, 1e-12);
  EXPECT_EQ(board.rows[1].flat_tracking->n, 4);
  ASSERT_TRUE(board.rows[1].flat_tracking->ci_low);
  // One difficulty: a success rate, no thresholds; a terrain the row never ran: no cell.
  const LeaderboardCell* flat = board.Cell(board.rows[0], "flat");
  ASSERT_NE(flat, nullptr);
  EXPECT_TRUE(flat->thresholds.empty());
  EXPECT_EQ(flat->success.successes, 4);
  EXPECT_EQ(board.Cell(board.rows[0], "stairs"), nullptr);
  // q ran no flat ground: no tracking error.
  EXPECT_FALSE(board.rows[2].flat_tracking.has_value());
}

TEST(Leaderboard, MarkdownGivesEachRobotATableInPhysicalUnits) {
  std::vector<EpisodeRow> episodes = Stairs("p", {10, 5, 0});
  const std::vector<EpisodeRow> climber = Stairs("climber", {10, 10, 10});
  episodes.insert(episodes.end(), climber.begin(), climber.end());
  const std::vector<EpisodeRow> faller = Stairs("faller", {0, 0, 0});
  episodes.insert(episodes.end(), faller.begin(), faller.end());
  const std::string md = LeaderboardMarkdown(BuildLeaderboard(episodes));
  EXPECT_NE(md.find("## Leaderboard"), std::string::npos) << md;
  EXPECT_NE(md.find("### go1\n\n| policy | flat tracking error (m/s) | stairs (step_height_m) |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| p | – | 50 %: 0.140 ["), std::string::npos) << md;
  EXPECT_NE(md.find("· 90 %: 0.0680 ["), std::string::npos) << md;
  EXPECT_NE(md.find("· falls 30/60 |"), std::string::npos) << md;
  // Success at or above the level everywhere: "≥ hardest"; below it already at the easiest: "< easiest".
  EXPECT_NE(md.find("| climber | – | 50 %: ≥ 0.230 · 90 %: ≥ 0.230 · falls 0/60 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| faller | – | 50 %: < 0.0500 · 90 %: < 0.0500 · falls 60/60 |"), std::string::npos) << md;
  EXPECT_EQ(LeaderboardMarkdown(Leaderboard{}), "");
}

TEST(Leaderboard, ChangeTableMarksCellsOutsideTheBaselineInterval) {
  const Leaderboard a = BuildLeaderboard(Stairs("p", {10, 5, 0}));
  // Worse: nothing climbs d 0.5 → the 50 % threshold at d 0.25 (riser 0.095), below A's interval (from 0.31).
  const std::string worse = LeaderboardChangeMarkdown(a, BuildLeaderboard(Stairs("p", {10, 0, 0})));
  EXPECT_NE(worse.find("## Leaderboard, A → B"), std::string::npos) << worse;
  EXPECT_NE(worse.find("50 %: 0.140 ["), std::string::npos) << worse;
  EXPECT_NE(worse.find("→ 0.0950 ["), std::string::npos) << worse;
  EXPECT_NE(worse.find("] ▼ · 90 %"), std::string::npos) << worse;
  EXPECT_NE(worse.find("falls 30 → 40"), std::string::npos) << worse;
  // Better: everything climbs → above the tested range, past A's upper end.
  const std::string better = LeaderboardChangeMarkdown(a, BuildLeaderboard(Stairs("p", {10, 10, 10})));
  EXPECT_NE(better.find("→ ≥ 0.230 ▲"), std::string::npos) << better;
  // The same run: every mark "=".
  const std::string same = LeaderboardChangeMarkdown(a, a);
  const std::string table = same.substr(same.find("### go1"));  // past the legend, which shows both marks
  EXPECT_EQ(table.find("▲"), std::string::npos) << table;
  EXPECT_EQ(table.find("▼"), std::string::npos) << table;
  EXPECT_NE(same.find("] = · 90 %"), std::string::npos) << same;
  // Rows only one side has are left out; no shared row, no section.
  EXPECT_EQ(LeaderboardChangeMarkdown(a, BuildLeaderboard(Stairs("other", {10, 5, 0}))), "");
}

}  // namespace
}  // namespace locobench::reports
