#include "reports/results_dir.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "common/error.h"
#include "common/output_file.h"
#include "common/random.h"
#include "reports/aggregation.h"
#include "reports/plots.h"
#include "reports/results_json.h"
#include "reports/summary_md.h"
#include "reports/trace.h"

namespace locobench::reports {

std::string SafeFileStem(std::string_view id) {
  std::string out;
  for (char c : id.substr(0, kMaxReadableStem)) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '-';
    out += keep ? c : '_';
  }
  // "." and ".." are not file names; a leading dot would hide the file.
  if (out.empty() || out.front() == '.') out.insert(out.begin(), '_');
  // The mapping above is many-to-one ("fwd:0.5" and "fwd_0.5"), and cut: the id's own hash tells them apart.
  char hash[16];
  std::snprintf(hash, sizeof hash, "-%08x", static_cast<unsigned>(HashName(id) & 0xffffffffu));
  return out + hash;
}

std::string TraceRelativePath(std::string_view id) { return "traces/" + SafeFileStem(id) + ".csv.gz"; }
std::string VelocityPlotRelativePath(std::string_view id) { return "plots/" + SafeFileStem(id) + "_velocity.png"; }
std::string FootPlotRelativePath(std::string_view id) { return "plots/" + SafeFileStem(id) + "_feet.png"; }
std::string TerrainPlotRelativePath(std::string_view id) { return "plots/" + SafeFileStem(id) + "_terrain.png"; }
std::string SuccessPlotRelativePath(std::string_view terrain, std::string_view axis) {
  const std::string name = axis == "difficulty" ? std::string(terrain) : std::string(terrain) + "/" + std::string(axis);
  return "plots/success_" + SafeFileStem(name) + ".png";
}

std::vector<SuccessCurvePlot> SuccessCurvePlots(const std::vector<AggregateRow>& aggregates) {
  std::vector<SuccessCurvePlot> plots;
  std::map<std::pair<std::string, std::string>, std::set<double>> points;
  for (const AggregateRow& a : aggregates) {
    const std::string axis = a.key.sweep.empty() ? "difficulty" : a.key.sweep.parameter;
    auto& xs = points[{a.key.terrain_type, axis}];
    xs.insert(AxisValue(a.key));
    if (xs.size() == 2) plots.push_back({a.key.terrain_type, axis});  // one point is not a curve
  }
  return plots;
}

void WriteEpisodeArtifacts(const std::string& dir, const metrics::EpisodeRecord& record, EpisodeRow* row,
                           const std::optional<HeightGrid>& terrain, const EpisodeArtifactOptions& options) {
  LOCO_DEMAND(row != nullptr, "WriteEpisodeArtifacts: null row");
  const Trace trace = MakeTrace(record);
  row->trace = TraceRelativePath(row->id);
  const size_t stride = options.trace_rate_hz > 0.0
                            ? std::max<size_t>(1, std::lround(1.0 / (options.trace_rate_hz * record.control_dt_s)))
                            : 1;
  WriteTraceCsv(stride > 1 ? EveryKthRow(trace, stride) : trace, dir + "/" + row->trace);
  if (trace.rows.empty()) return;  // an episode that failed before its first step has nothing to draw
  char difficulty[16];
  std::snprintf(difficulty, sizeof(difficulty), "%.2f", row->difficulty);
  const std::string sweep =
      row->sweep.empty() ? "" : " / " + row->sweep.parameter + " " + FormatSignificant(row->sweep.value, 3);
  const std::string title = row->robot + " / " + row->policy + " / " + row->terrain_type + " " + difficulty + sweep +
                            " / " + row->command.name + " / seed " + std::to_string(row->seed);
  // Titles leave out the detail ("fell at 7.30 s", not what touched): the foot plot's legend names it.
  const std::string full_title = title + " (" + ShortOutcome(*row) + ")";
  if (options.velocity_plot) PlotVelocityTracking(trace, full_title, dir + "/" + VelocityPlotRelativePath(row->id));
  if (options.foot_plot) {
    FootPlotOptions foot;
    foot.window_s = options.foot_plot_window_s;
    if (row->status != EpisodeStatus::kCompleted && std::isfinite(record.termination_time_s)) {
      foot.end_time_s = record.termination_time_s;
      foot.end_label = Outcome(*row);
    }
    PlotFootHeights(trace, full_title, dir + "/" + FootPlotRelativePath(row->id), foot);
  }
  if (terrain && options.terrain_plot) {
    PlotTerrainTopView(*terrain, trace, full_title, dir + "/" + TerrainPlotRelativePath(row->id));
  }
}

void WriteResultsDirectory(const std::string& dir, Results* results, const ReplaySources& replay) {
  LOCO_DEMAND(results != nullptr, "WriteResultsDirectory: null results");
  FillAggregatesAndThresholds(results);
  WriteResultsJson(*results, dir + "/results.json");
  WriteSummaryMarkdown(*results, dir + "/summary.md");
  for (const SuccessCurvePlot& plot : SuccessCurvePlots(results->aggregates)) {
    PlotSuccessVsDifficulty(results->aggregates, results->thresholds, plot.terrain_type, "",
                            dir + "/" + SuccessPlotRelativePath(plot.terrain_type, plot.axis), plot.axis);
  }
  WriteFileAtomically(dir + "/report.html", HtmlReport(*results, dir, replay));  // last: it shows the plots
}

}  // namespace locobench::reports
