#include "reports/summary_md.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "common/json_fields.h"
#include "common/output_file.h"
#include "reports/aggregation.h"
#include "reports/gate_rules.h"
#include "reports/leaderboard_markdown.h"

namespace locobench::reports {
namespace {

std::string Cell(const metrics::MetricSummary& s) {
  if (!s.mean) return "–";
  std::string out = FormatSignificant(*s.mean);
  if (s.ci_low && s.ci_high) out += " [" + FormatSignificant(*s.ci_low) + ", " + FormatSignificant(*s.ci_high) + "]";
  if (s.n_missing > 0) out += " (n=" + std::to_string(s.n) + ")";
  return out;
}

std::string SuccessCell(const metrics::SuccessRate& r) {
  if (!r.rate) return "–";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%d/%d = %.0f %% [%.0f, %.0f]", r.successes, r.n, 100.0 * *r.rate,
                100.0 * r.lower.value_or(0.0), 100.0 * r.upper.value_or(1.0));
  return buf;
}

// The "ended early" column: episodes that stopped before their time, by status; "none" when every one ran to the
// end (whether they reached the goal is the success column's).
std::string StatusCell(const AggregateRow& a) {
  std::string out;
  for (const char* s : {"fell", "left_terrain", "diverged", "error"}) {
    const auto it = a.status_counts.find(s);
    if (it == a.status_counts.end() || it->second == 0) continue;
    if (!out.empty()) out += ", ";
    out += std::string(s) + " " + std::to_string(it->second);
  }
  return out.empty() ? "none" : out;
}

// A `|` inside a cell would split the Markdown table.
std::string Escape(const std::string& s) { return EscapeMarkdownCell(s); }

std::string OptionalCell(const std::optional<double>& v) { return v ? FormatSignificant(*v) : "–"; }

// The gait each policy ran with (context.inputs.policies[].gait: a package's own unless the suite or its entry set a
// field) and what its suite asked beyond its training (outside_training), as header lines.
std::string GaitLines(const Context& c) {
  const nlohmann::json& policies = c.inputs.value("policies", nlohmann::json::array());
  std::string gaits, outside;
  for (const nlohmann::json& p : policies) {
    if (!p.is_object() || !p.contains("gait") || !p["gait"].is_object()) continue;
    const nlohmann::json& g = p["gait"];
    const std::string label = Escape(p.value("label", std::string("?")));
    std::string text = label + " " + FormatNumber(g.value("frequency_hz", 0.0)) + " Hz, stance " +
                       FormatNumber(g.value("stance_ratio", 0.0)) + ", swing " +
                       FormatNumber(g.value("swing_height_m", 0.0)) + " m";
    const nlohmann::json offsets = g.value("phase_offsets", nlohmann::json::array());
    if (offsets != nlohmann::json({0.5, 0.0, 0.0}) && offsets.size() == 3) {
      text += ", phase offsets [" + FormatNumber(offsets[0].get<double>()) + ", " +
              FormatNumber(offsets[1].get<double>()) + ", " + FormatNumber(offsets[2].get<double>()) + "]";
    }
    if (g.value("body_height_m", 0.0) != 0.0) text += ", body " + FormatNumber(g.value("body_height_m", 0.0)) + " m";
    gaits += (gaits.empty() ? "" : "; ") + text;
    for (const nlohmann::json& m : p.value("outside_training", nlohmann::json::array())) {
      if (m.is_string()) outside += (outside.empty() ? "" : "; ") + label + ": " + Escape(m.get<std::string>());
    }
  }
  std::string md;
  if (!gaits.empty()) md += "- gait: " + gaits + "\n";
  if (!outside.empty()) md += "- **outside training**: " + outside + "\n";
  return md;
}

}  // namespace

std::string EscapeMarkdownCell(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '|':
        out += "\\|";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '`':
        out += "\\`";
        break;
      case '<':
        out += "&lt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '\r':
      case '\n':
        out += ' ';
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string FormatSignificant(double value, int digits) {
  if (!std::isfinite(value)) return "–";
  char buf[48];
  const double mag = value == 0.0 ? 0.0 : std::floor(std::log10(std::abs(value)));
  if (value != 0.0 && (mag >= 5 || mag < -3)) {
    std::snprintf(buf, sizeof(buf), "%.*e", digits - 1, value);
  } else {
    const int decimals = std::max(0, digits - 1 - static_cast<int>(mag));
    std::snprintf(buf, sizeof(buf), "%.*f", decimals, value);
  }
  return buf;
}

std::string IdenticalSeedsWarning(const std::vector<AggregateRow>& aggregates) {
  std::vector<std::string> cells;
  for (const AggregateRow& a : aggregates) {
    if (a.identical_across_seeds) cells.push_back(CellLabel(a.key));
  }
  if (cells.empty()) return "";
  std::string named;
  for (size_t i = 0; i < std::min<size_t>(cells.size(), 5); ++i) named += (i ? ", " : "") + cells[i];
  if (cells.size() > 5) named += ", …";
  return std::to_string(cells.size()) + " of " + std::to_string(aggregates.size()) +
         " cells have episodes identical across their seeds: one trajectory counted n times, so their rates and "
         "intervals say nothing about seed variation (give the suite a noise source: initial.joint_noise_rad, "
         "initial.random_yaw, randomisation): " +
         named;
}

std::string SummaryMarkdown(const Results& results, const SummaryOptions& options) {
  const Context& c = results.context;
  std::string md = "# locobench results\n\n";
  md += "- commit: `" + (c.git_commit.empty() ? std::string("unknown") : c.git_commit) + "`, build " +
        c.build_type + ", locobench " + c.locobench_version + ", Bullet " + c.bullet_version + "\n";
  md += "- host: " + c.host + " (" + c.cpu + "), " + std::to_string(c.jobs) + " jobs, " + c.created_utc + "\n";
  md += "- episodes: " + std::to_string(results.episodes.size()) +
        "; intervals are 95 %: Wilson for success rates, "
        "Student t for metric means\n";
  md += GaitLines(c);
  if (const std::string warning = IdenticalSeedsWarning(results.aggregates); !warning.empty()) {
    md += "- **warning**: " + EscapeMarkdownCell(warning) + "\n";
  }
  md += "\n";
  if (const std::string board = LeaderboardMarkdown(BuildLeaderboard(results.episodes)); !board.empty()) {
    md += board + "\n";
  }

  // A suite with sweeps gets a column for each row's sweep point ("friction 0.4").
  const bool sweeps = std::any_of(results.aggregates.begin(), results.aggregates.end(),
                                  [](const AggregateRow& a) { return !a.key.sweep.empty(); });
  md += "## Aggregates\n\n| robot | policy | terrain | difficulty | " + std::string(sweeps ? "sweep | " : "") +
        "command | n | ended early | success |";
  for (const std::string& m : options.metric_columns) md += ' ' + m + " |";
  md += "\n|---|---|---|---:|" + std::string(sweeps ? "---|" : "") + "---|---:|---|---|";
  for (size_t i = 0; i < options.metric_columns.size(); ++i) md += "---|";
  md += "\n";
  std::map<std::string, std::vector<std::string>> swept;  // per terrain: the parameters its difficulty sweeps
  for (const AggregateRow& a : results.aggregates) {
    if (!swept.count(a.key.terrain_type))
      swept[a.key.terrain_type] = SweptParams(results.aggregates, a.key.terrain_type);
  }
  for (const AggregateRow& a : results.aggregates) {
    // The difficulty with what it means: "0.5 (step_height_m 0.14)".
    std::string difficulty = FormatSignificant(a.key.difficulty, 2);
    std::string physical;
    for (const auto& [name, value] : a.terrain_params) {
      const std::vector<std::string>& names = swept[a.key.terrain_type];
      if (std::find(names.begin(), names.end(), name) == names.end()) continue;
      physical += (physical.empty() ? "" : ", ") + Escape(name) + " " + FormatSignificant(value, 3);
    }
    if (!physical.empty()) difficulty += " (" + physical + ")";
    const std::string sweep_cell =
        a.key.sweep.empty() ? "–" : Escape(a.key.sweep.parameter) + " " + FormatSignificant(a.key.sweep.value, 3);
    md += "| " + Escape(a.key.robot) + " | " + Escape(a.key.policy) + " | " + Escape(a.key.terrain_type) + " | " +
          difficulty + " | " + (sweeps ? sweep_cell + " | " : "") + Escape(a.key.command) + " | " +
          std::to_string(a.n_episodes) + " | " + StatusCell(a) + " | " + SuccessCell(a.success_rate) + " |";
    for (const std::string& m : options.metric_columns) {
      const auto it = a.metrics.find(m);
      // Appended piecewise: `" " + temporary` trips a false GCC 12 -Wrestrict warning.
      md += ' ';
      md += it == a.metrics.end() ? std::string("–") : Cell(it->second);
      md += " |";
    }
    md += "\n";
  }

  if (!results.thresholds.empty()) {
    // Sweep curves run along their parameter (at one difficulty); the axis column says which.
    const bool axes = std::any_of(results.thresholds.begin(), results.thresholds.end(),
                                  [](const ThresholdRow& t) { return t.axis != "difficulty"; });
    if (axes) {
      md += "\n## Where success falls through 50 %\n\n";
      md +=
          "| robot | policy | terrain | command | axis | threshold | interval | in physical units | status |\n"
          "|---|---|---|---|---|---:|---|---|---|\n";
    } else {
      md += "\n## Difficulty at which success falls through 50 %\n\n";
      md +=
          "| robot | policy | terrain | command | difficulty | interval | in terrain units | status |\n"
          "|---|---|---|---|---:|---|---|---|\n";
    }
    for (const ThresholdRow& t : results.thresholds) {
      std::string physical;
      for (const SweptParamAtThreshold& p : t.params) {
        physical += (physical.empty() ? "" : "; ") + Escape(p.name) + " " + OptionalCell(p.value) + " [" +
                    OptionalCell(p.lower) + ", " + OptionalCell(p.upper) + "]";
      }
      const std::string axis =
          t.axis == "difficulty" ? "difficulty" : Escape(t.axis) + " at d " + FormatSignificant(t.at_difficulty, 2);
      md += "| " + Escape(t.robot) + " | " + Escape(t.policy) + " | " + Escape(t.terrain_type) + " | " +
            Escape(t.command) + " | " + (axes ? axis + " | " : "") + OptionalCell(t.threshold.difficulty) + " | [" +
            OptionalCell(t.threshold.lower) + ", " + OptionalCell(t.threshold.upper) + "] | " +
            (physical.empty() ? std::string("–") : physical) + " | " + metrics::ToString(t.threshold.status) + " |\n";
    }
    md += std::string("\n\"–\" in an interval: beyond the tested ") + (axes ? "values" : "difficulties") +
          " on that side.\n";
  }
  return md;
}

void WriteSummaryMarkdown(const Results& results, const std::string& path, const SummaryOptions& options) {
  WriteFileAtomically(path, SummaryMarkdown(results, options));
}

}  // namespace locobench::reports
