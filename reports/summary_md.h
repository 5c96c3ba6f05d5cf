// summary.md: the leaderboard (leaderboard_markdown.h) first, then the aggregate table of a results directory in
// Markdown (readable on GitHub and in a terminal), and the difficulty thresholds. Numbers at 3 significant digits;
// "mean [ci_low, ci_high]" (95 % t-interval) when an interval exists, the mean alone for one episode, "–" when no
// episode had a value.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "reports/results_model.h"

namespace locobench::reports {

struct SummaryOptions {
  // Metric columns after the success rate, in order.
  std::vector<std::string> metric_columns{"lin_vel_error_mps", "yaw_rate_error_radps", "progress_ratio",
                                          "time_to_fall_s",    "foot_clearance_m",     "cost_of_transport",
                                          "torque_saturation_ratio"};
};

std::string SummaryMarkdown(const Results& results, const SummaryOptions& options = {});
// The warning for cells whose episodes are identical across seeds (AggregateRow::identical_across_seeds), naming
// the first five; empty when there are none. summary.md and `run` print it.
std::string IdenticalSeedsWarning(const std::vector<AggregateRow>& aggregates);
void WriteSummaryMarkdown(const Results& results, const std::string& path, const SummaryOptions& options = {});

// "0.123", "12.3", "1.23e+04": 3 significant digits.
std::string FormatSignificant(double value, int digits = 3);

// Text for a GFM table cell that renders as itself: `|`, `\` and backticks backslash-escaped, `<` and `&` as entities
// (no raw HTML, no entity of the name's own; a `>` inside a row starts nothing), CR and LF as spaces (a row stays one
// line). Names in summary.md and compare's tables.
std::string EscapeMarkdownCell(std::string_view text);

}  // namespace locobench::reports
