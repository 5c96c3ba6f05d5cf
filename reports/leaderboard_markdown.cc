#include "reports/leaderboard_markdown.h"

#include <algorithm>
#include <cstdio>
#include <map>

#include "reports/summary_md.h"

namespace locobench::reports {
namespace {

std::string E(const std::string& text) { return EscapeMarkdownCell(text); }
std::string Num(const std::optional<double>& v) { return v ? FormatSignificant(*v) : "–"; }

std::string Percent(double fraction) {
  char buf[16];
  std::snprintf(buf, sizeof(buf), "%.0f", 100.0 * fraction);
  return buf;
}

std::string RateText(const metrics::SuccessRate& r) {
  if (!r.rate) return "–";
  return std::to_string(r.successes) + "/" + std::to_string(r.n) + " = " + Percent(*r.rate) + " % [" +
         Percent(r.lower.value_or(0.0)) + ", " + Percent(r.upper.value_or(1.0)) + "]";
}

std::string FallsText(const LeaderboardCell& c) {
  return "falls " + std::to_string(c.falls) + "/" + std::to_string(c.n_episodes);
}

std::string TrackingText(const std::optional<metrics::MetricSummary>& s) {
  if (!s || !s->mean) return "–";
  std::string out = FormatSignificant(*s->mean);
  if (s->ci_low && s->ci_high)
    out += " [" + FormatSignificant(*s->ci_low) + ", " + FormatSignificant(*s->ci_high) + "]";
  return out;
}

std::string CellText(const LeaderboardCell& c) {
  if (c.thresholds.empty()) return "success " + RateText(c.success) + " · " + FallsText(c);
  std::string out;
  for (const LeaderboardThreshold& t : c.thresholds) {
    out += Percent(t.threshold.level) + " %: " + ThresholdText(c, t) + " · ";
  }
  return out + FallsText(c);
}

// The column's parameter: the first one a cell of that terrain names.
std::map<std::string, std::string> ColumnParams(const std::vector<const Leaderboard*>& boards) {
  std::map<std::string, std::string> out;
  for (const Leaderboard* board : boards) {
    for (const LeaderboardRow& row : board->rows) {
      for (const LeaderboardCell& c : row.cells) {
        if (!out.count(c.terrain) && !c.params_at_easiest.empty()) out[c.terrain] = c.params_at_easiest.front().first;
      }
    }
  }
  return out;
}

std::string Header(const std::vector<std::string>& terrains, const std::map<std::string, std::string>& params) {
  std::string md = "| policy | flat tracking error (m/s) |";
  std::string rule = "|---|---|";
  for (const std::string& t : terrains) {
    const auto it = params.find(t);
    // Appended piecewise: `" " + temporary` trips a false GCC 12 -Wrestrict warning.
    md += ' ';
    md += E(t);
    if (it != params.end()) md += " (" + E(it->second) + ")";
    md += " |";
    rule += "---|";
  }
  return md + "\n" + rule + "\n";
}

std::vector<std::string> RobotOrder(const std::vector<LeaderboardRow>& rows) {
  std::vector<std::string> order;
  for (const LeaderboardRow& r : rows) {
    if (std::find(order.begin(), order.end(), r.robot) == order.end()) order.push_back(r.robot);
  }
  return order;
}

std::string PolicyLabel(const LeaderboardRow& row) {
  std::string label = RowLabel(row);
  return label.substr(row.robot.size() + 3);  // without "robot / ": the table is the robot's
}

// "A → B ▲": B outside A's interval on the side that is better.
std::string Mark(double b, double a_lower, double a_upper, bool higher_is_better) {
  if (b >= a_lower && b <= a_upper) return "=";
  return (b > a_upper) == higher_is_better ? "▲" : "▼";
}

std::string ThresholdChange(const LeaderboardCell& a, const LeaderboardCell& b) {
  if (a.thresholds.size() != b.thresholds.size() || a.thresholds.empty()) {
    return "success " + RateText(a.success) + " → " + RateText(b.success) + " " +
           (a.success.rate && b.success.rate
                ? Mark(*b.success.rate, a.success.lower.value_or(0.0), a.success.upper.value_or(1.0), true)
                : "") +
           " · falls " + std::to_string(a.falls) + " → " + std::to_string(b.falls);
  }
  std::string out;
  for (size_t i = 0; i < a.thresholds.size(); ++i) {
    const LeaderboardThreshold &ta = a.thresholds[i], &tb = b.thresholds[i];
    out += Percent(ta.threshold.level) + " %: " + ThresholdText(a, ta) + " → " + ThresholdText(b, tb) + " " +
           Mark(tb.bounds.point, ta.bounds.lower, ta.bounds.upper, true) + " · ";
  }
  return out + "falls " + std::to_string(a.falls) + " → " + std::to_string(b.falls);
}

}  // namespace

std::string ThresholdText(const LeaderboardCell& cell, const LeaderboardThreshold& t) {
  const bool physical = !t.params.empty();
  const auto end_value = [&](const TerrainParams& at, double difficulty) {
    return physical && !at.empty() ? FormatSignificant(at.front().second) : "d " + FormatSignificant(difficulty);
  };
  switch (t.threshold.status) {
    case metrics::ThresholdStatus::kAboveRange:
      return "≥ " + end_value(cell.params_at_hardest, cell.difficulties.back());
    case metrics::ThresholdStatus::kBelowRange:
      return "< " + end_value(cell.params_at_easiest, cell.difficulties.front());
    case metrics::ThresholdStatus::kNoData:
      return "–";
    case metrics::ThresholdStatus::kCrossed:
      break;
  }
  if (!physical) {
    return "d " + Num(t.threshold.difficulty) + " [" + Num(t.threshold.lower) + ", " + Num(t.threshold.upper) + "]";
  }
  const SweptParamAtThreshold& p = t.params.front();
  return Num(p.value) + " [" + Num(p.lower) + ", " + Num(p.upper) + "]";
}

std::string LeaderboardMarkdown(const Leaderboard& board) {
  if (board.rows.empty()) return "";
  std::string md =
      "## Leaderboard\n\nPer robot: each policy's flat tracking error (lin_vel_error_mps, m/s, mean [95 %]) and, per "
      "terrain, where success falls through 50 % and 90 % in the terrain's physical parameter (the column's; "
      "interval from the Wilson bounds; \"≥ x\": still above the level at the hardest tested value x, \"< x\": "
      "below it at the easiest), or at one difficulty its success rate; and the falls. Commands pooled.\n";
  const std::map<std::string, std::string> params = ColumnParams({&board});
  for (const std::string& robot : RobotOrder(board.rows)) {
    md += "\n### " + E(robot) + "\n\n" + Header(board.terrains, params);
    for (const LeaderboardRow& row : board.rows) {
      if (row.robot != robot) continue;
      md += "| " + E(PolicyLabel(row)) + " | " + TrackingText(row.flat_tracking) + " |";
      for (const std::string& t : board.terrains) {
        const LeaderboardCell* c = board.Cell(row, t);
        md += ' ';
        md += c ? CellText(*c) : std::string("–");
        md += " |";
      }
      md += "\n";
    }
  }
  return md;
}

std::string LeaderboardChangeMarkdown(const Leaderboard& a, const Leaderboard& b) {
  const std::map<std::string, std::string> params = ColumnParams({&a, &b});
  std::vector<std::string> terrains;
  for (const std::string& t : a.terrains) {
    if (std::find(b.terrains.begin(), b.terrains.end(), t) != b.terrains.end()) terrains.push_back(t);
  }
  std::string body;
  for (const std::string& robot : RobotOrder(a.rows)) {
    std::string table;
    for (const LeaderboardRow& ra : a.rows) {
      if (ra.robot != robot) continue;
      const LeaderboardRow* rb = nullptr;
      for (const LeaderboardRow& r : b.rows) {
        if (RowLabel(r) == RowLabel(ra)) rb = &r;
      }
      if (!rb) continue;
      std::string tracking = TrackingText(ra.flat_tracking) + " → " + TrackingText(rb->flat_tracking);
      if (ra.flat_tracking && rb->flat_tracking && rb->flat_tracking->mean && ra.flat_tracking->ci_low &&
          ra.flat_tracking->ci_high) {
        tracking += " " + Mark(*rb->flat_tracking->mean, *ra.flat_tracking->ci_low, *ra.flat_tracking->ci_high, false);
      }
      table += "| " + E(PolicyLabel(ra)) + " | " + tracking + " |";
      for (const std::string& t : terrains) {
        const LeaderboardCell *ca = a.Cell(ra, t), *cb = b.Cell(*rb, t);
        table += ' ';
        table += ca && cb ? ThresholdChange(*ca, *cb) : std::string("–");
        table += " |";
      }
      table += "\n";
    }
    if (!table.empty()) {
      body += "\n### " + E(robot) + "\n\n" + Header(terrains, params) + table;
    }
  }
  if (body.empty()) return "";
  return "\n## Leaderboard, A → B\n\nThe leaderboard of each run (summary.md's first section), A → B: ▲ better, ▼ "
         "worse where B's value lies outside A's 95 % interval (a threshold on the difficulty axis, higher better; the "
         "tracking error, lower better; a success rate, higher better), = inside it.\n" +
         body;
}

}  // namespace locobench::reports
