#include "reports/results_dir.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "common/error.h"
#include "reports/aggregation.h"
#include "reports/atomic_file.h"
#include "reports/plots.h"
#include "reports/results_json.h"
#include "reports/summary_md.h"
#include "reports/trace.h"

namespace locobench::reports {

std::string SafeFileStem(std::string_view id) {
  std::string out;
  for (char c : id) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '-';
    out += keep ? c : '_';
  }
  // "." and ".." are not file names; a leading dot would hide the file.
  if (out.empty() || out.front() == '.') out.insert(out.begin(), '_');
  return out;
}

std::string TraceRelativePath(std::string_view id) { return "traces/" + SafeFileStem(id) + ".csv.gz"; }
std::string VelocityPlotRelativePath(std::string_view id) { return "plots/" + SafeFileStem(id) + "_velocity.png"; }
std::string FootPlotRelativePath(std::string_view id) { return "plots/" + SafeFileStem(id) + "_feet.png"; }
std::string TerrainPlotRelativePath(std::string_view id) { return "plots/" + SafeFileStem(id) + "_terrain.png"; }
std::string SuccessPlotRelativePath(std::string_view terrain) { return "plots/success_" + SafeFileStem(terrain) + ".png"; }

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
  const std::string title = row->robot + " / " + row->policy + " / " + row->terrain_type + " " + difficulty + " / " +
                            row->command.name + " / seed " + std::to_string(row->seed) + " (" +
                            std::string(ToString(row->status)) + ")";
  if (options.velocity_plot) PlotVelocityTracking(trace, title, dir + "/" + VelocityPlotRelativePath(row->id));
  if (options.foot_plot) PlotFootHeights(trace, title, dir + "/" + FootPlotRelativePath(row->id));
  if (terrain && options.terrain_plot) {
    PlotTerrainTopView(*terrain, trace, title, dir + "/" + TerrainPlotRelativePath(row->id));
  }
}

void WriteResultsDirectory(const std::string& dir, Results* results, const ReplaySources& replay) {
  LOCO_DEMAND(results != nullptr, "WriteResultsDirectory: null results");
  FillAggregatesAndThresholds(results);
  WriteResultsJson(*results, dir + "/results.json");
  WriteSummaryMarkdown(*results, dir + "/summary.md");
  std::map<std::string, std::set<double>> difficulties;
  for (const AggregateRow& a : results->aggregates) difficulties[a.key.terrain_type].insert(a.key.difficulty);
  for (const auto& [terrain, levels] : difficulties) {
    if (levels.size() < 2) continue;  // one difficulty is a point, not a curve
    PlotSuccessVsDifficulty(results->aggregates, results->thresholds, terrain, "",
                            dir + "/" + SuccessPlotRelativePath(terrain));
  }
  WriteFileAtomically(dir + "/report.html", HtmlReport(*results, dir, replay));  // last: it shows the plots
}

}  // namespace locobench::reports
