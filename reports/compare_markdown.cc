#include "reports/compare_markdown.h"

#include <map>

#include "reports/leaderboard_markdown.h"
#include "reports/summary_md.h"

namespace locobench::reports {
namespace {

std::string Opt(const std::optional<double>& v) { return v ? FormatSignificant(*v) : "–"; }

std::string E(const std::string& text) { return EscapeMarkdownCell(text); }

std::string Cell(const AggregateKey& k) {
  const std::string sweep =
      k.sweep.empty() ? "" : ", " + E(k.sweep.parameter) + " " + FormatSignificant(k.sweep.value, 3);
  return E(k.robot) + " | " + E(k.policy) + " | " + E(k.terrain_type) + " | " + FormatSignificant(k.difficulty, 2) +
         sweep + " | " + E(k.command);
}

// At most `limit` ids, then how many more.
std::string IdList(const std::vector<std::string>& ids, size_t limit = 5) {
  std::string out;
  for (size_t i = 0; i < ids.size() && i < limit; ++i) out += (i ? ", " : "") + E(ids[i]);
  if (ids.size() > limit) out += " and " + std::to_string(ids.size() - limit) + " more";
  return out;
}

std::string GateSection(const std::vector<GateCheck>& checks, bool allow_underpowered) {
  std::vector<std::string> rules;                            // in the checks' order: no_errors, then the rules as given
  std::map<std::string, std::map<CheckResult, int>> counts;  // rule → result → n
  for (const GateCheck& c : checks) {
    if (!counts.count(c.rule)) rules.push_back(c.rule);
    ++counts[c.rule][c.result];
  }
  int failed = 0, underpowered = 0;
  for (const GateCheck& c : checks) {
    failed += c.result == CheckResult::kFail;
    underpowered += c.result == CheckResult::kUnderpowered;
  }
  const std::string of = " of " + std::to_string(checks.size()) + " checks";
  std::string md;
  if (failed > 0) {
    md = "**Verdict: regression** (" + std::to_string(failed) + of + " failed)\n\n";
  } else if (underpowered > 0 && !allow_underpowered) {
    md = "**Verdict: cannot tell** (none failed, but " + std::to_string(underpowered) + of +
         " are underpowered: too few pairs or too wide intervals to detect their rule's magnitude; more seeds, or "
         "--allow-underpowered)\n\n";
  } else {
    md = "**Verdict: pass** (" + std::to_string(checks.size()) + " checks, none failed" +
         (underpowered > 0 ? ", " + std::to_string(underpowered) + " underpowered, allowed" : std::string()) + ")\n\n";
  }
  md += "| rule | pass | fail | underpowered | n/a |\n|---|---:|---:|---:|---:|\n";
  for (const std::string& rule : rules) {
    const std::map<CheckResult, int>& n = counts.at(rule);
    const auto get = [&n](CheckResult r) { return std::to_string(n.count(r) ? n.at(r) : 0); };
    md += "| " + E(rule) + " | " + get(CheckResult::kPass) + " | " + get(CheckResult::kFail) + " | " +
          get(CheckResult::kUnderpowered) + " | " + get(CheckResult::kNotApplicable) + " |\n";
  }
  for (const CheckResult listed : {CheckResult::kFail, CheckResult::kUnderpowered}) {
    if ((listed == CheckResult::kFail ? failed : underpowered) == 0) continue;
    md += std::string("\n") + (listed == CheckResult::kFail ? "Failed" : "Underpowered") +
          ":\n\n| rule | cell | measured |\n|---|---|---|\n";
    for (const GateCheck& c : checks) {
      if (c.result == listed) md += "| " + E(c.rule) + " | " + E(c.subject) + " | " + E(c.message) + " |\n";
    }
  }
  return md;
}

std::string SuccessSection(const Comparison& c) {
  std::string md =
      "\n## Success (paired, exact McNemar)\n\n"
      "| robot | policy | terrain | difficulty | command | pairs | A | B | A only | B only | drop | p | errors A/B |\n"
      "|---|---|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---|\n";
  for (const CellComparison& cell : c.cells) {
    const SuccessComparison& s = cell.success;
    md += "| " + Cell(cell.key) + " | " + std::to_string(s.n) + " | " + Opt(s.rate_a) + " | " + Opt(s.rate_b) + " | " +
          std::to_string(s.a_only) + " | " + std::to_string(s.b_only) + " | " + Opt(s.drop) + " | " +
          FormatSignificant(s.p_value) + " | " + std::to_string(cell.errors_a) + "/" + std::to_string(cell.errors_b) +
          (cell.unscored ? ", " + std::to_string(cell.unscored) + " unscored" : "") + " |\n";
  }
  return md;
}

std::string MetricSection(const Comparison& c) {
  std::string md =
      "\n## Metrics (paired differences B − A, 95 % t-interval)\n\n"
      "| robot | policy | terrain | difficulty | command | metric | n | A | B | B − A [95 %] | verdict |\n"
      "|---|---|---|---:|---|---|---:|---:|---:|---|---|\n";
  bool any = false;
  for (const CellComparison& cell : c.cells) {
    for (const MetricComparison& m : cell.metrics) {
      any = true;
      std::string diff = Opt(m.mean_difference);
      if (m.ci_low && m.ci_high)
        diff += " [" + FormatSignificant(*m.ci_low) + ", " + FormatSignificant(*m.ci_high) + "]";
      md += "| " + Cell(cell.key) + " | " + E(m.metric) + " | " + std::to_string(m.n) + " | " + Opt(m.mean_a) + " | " +
            Opt(m.mean_b) + " | " + diff + " | " + m.verdict + " |\n";
    }
  }
  return any ? md : "";
}

std::string ThresholdSection(const Comparison& c) {
  if (c.thresholds.empty()) return "";
  std::string md =
      "\n## Thresholds (difficulty, or a swept parameter's value, at 50 % success [interval])\n\n"
      "| robot | policy | terrain | command | A | B | drop | intervals |\n|---|---|---|---|---|---|---:|---|\n";
  for (const ThresholdComparison& t : c.thresholds) {
    const std::string axis =
        t.axis == "difficulty" ? "" : ", " + E(t.axis) + " at d " + FormatSignificant(t.at_difficulty, 2);
    md += "| " + E(t.robot) + " | " + E(t.policy) + " | " + E(t.terrain_type) + axis + " | " + E(t.command) + " | " +
          ThresholdBoundsText(t.a) + " | " + ThresholdBoundsText(t.b) + " | " + FormatSignificant(t.drop) + " | " +
          (t.significant ? "B below A" : "overlap") + " |\n";
  }
  return md;
}

std::string UnpairedSection(const Comparison& c) {
  std::string md;
  for (const AggregateKey& k : c.only_in_a) md += "- cell only in A: " + E(CellLabel(k)) + "\n";
  for (const AggregateKey& k : c.only_in_b) md += "- cell only in B: " + E(CellLabel(k)) + "\n";
  if (!c.unpaired_a.empty()) {
    md +=
        "- " + std::to_string(c.unpaired_a.size()) + " episodes of A without a partner: " + IdList(c.unpaired_a) + "\n";
  }
  if (!c.unpaired_b.empty()) {
    md +=
        "- " + std::to_string(c.unpaired_b.size()) + " episodes of B without a partner: " + IdList(c.unpaired_b) + "\n";
  }
  return md.empty() ? "" : "\n## Not compared\n\n" + md;
}

}  // namespace

std::string ComparisonMarkdown(const Comparison& c, const std::vector<GateCheck>& checks, bool allow_underpowered) {
  std::string md = "# locobench compare\n\nA (baseline): " + E(c.a_label) + ", B (candidate): " + E(c.b_label) + "; " +
                   std::to_string(c.pairs()) + " episode pairs in " + std::to_string(c.cells.size()) + " cells.\n\n";
  md += GateSection(checks, allow_underpowered);
  md += LeaderboardChangeMarkdown(c.leaderboard_a, c.leaderboard_b);
  md += SuccessSection(c);
  md += MetricSection(c);
  md += ThresholdSection(c);
  md += UnpairedSection(c);
  return md;
}

}  // namespace locobench::reports
