// The results directory (docs/results.md): file names, and the two calls a runner makes to fill it.
//
//   DIR/results.json                      ResultsToJsonString (results_json.h)
//   DIR/summary.md                        SummaryMarkdown (summary_md.h)
//   DIR/traces/<stem>.csv                 per marked episode: trace.h
//   DIR/plots/<stem>_velocity.png         per marked episode: commanded vs measured velocities (Fig. 8)
//   DIR/plots/<stem>_feet.png             per marked episode: foot heights over the terrain (Fig. 7)
//   DIR/plots/<stem>_terrain.png          per marked episode with a height grid: top view and base path
//   DIR/plots/success_<terrain>.png       per terrain type with two or more difficulties: the sweep curve
//   DIR/report.html                       HtmlReport (html_report.h): tables, curves, traced episodes, 3D replays
// <stem> is the episode id made file-name safe (SafeFileStem).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "metrics/episode_record.h"
#include "reports/height_grid.h"
#include "reports/html_report.h"
#include "reports/results_model.h"

namespace locobench::reports {

// A file-name stem for an id that no other id shares: its first kMaxReadableStem characters with every character
// outside [A-Za-z0-9.-] made '_' (and a leading '.' prefixed), then '-' and 8 hex digits of the whole id's FNV-1a hash
// ("go1/builtin:trot/flat@0/fwd:0.5/seed3" → "go1_builtin_trot_flat_0_fwd_0.5_seed3-1c9e0f2a"). Two ids share a stem
// only if their readable parts and 32-bit hashes both agree; at most kMaxReadableStem + 9 characters.
inline constexpr size_t kMaxReadableStem = 96;
std::string SafeFileStem(std::string_view id);

std::string TraceRelativePath(std::string_view episode_id);          // "traces/<stem>.csv.gz"
std::string VelocityPlotRelativePath(std::string_view episode_id);   // "plots/<stem>_velocity.png"
std::string FootPlotRelativePath(std::string_view episode_id);       // "plots/<stem>_feet.png"
std::string TerrainPlotRelativePath(std::string_view episode_id);    // "plots/<stem>_terrain.png"
// "plots/success_<stem of terrain>.png"; a sweep's curve "plots/success_<stem of terrain/axis>.png".
std::string SuccessPlotRelativePath(std::string_view terrain_type, std::string_view axis = "difficulty");

// The success curves a results directory draws: per terrain type and axis ("difficulty" or a swept parameter) with
// at least two points on it, in aggregate order.
struct SuccessCurvePlot {
  std::string terrain_type, axis;
};
std::vector<SuccessCurvePlot> SuccessCurvePlots(const std::vector<AggregateRow>& aggregates);

// What a marked episode gets besides its trace (a suite's "plots" and "trace_rate_hz", docs/suites.md).
struct EpisodeArtifactOptions {
  // > 0: about that many trace rows per second (every k-th control step, the last one always); plots are drawn from
  // every step either way. 0: every control step.
  double trace_rate_hz = 0.0;
  bool velocity_plot = true;
  bool foot_plot = true;
  bool terrain_plot = true;  // drawn only when a height grid is given
  std::optional<std::pair<double, double>> foot_plot_window_s;  // the foot plot's window; empty: its default
};

// For one episode the suite marks: writes its trace and the plots the options ask for under dir, and sets row->trace
// to the trace's relative path. Call before WriteResultsDirectory.
void WriteEpisodeArtifacts(const std::string& dir, const metrics::EpisodeRecord& record, EpisodeRow* row,
                           const std::optional<HeightGrid>& terrain = std::nullopt,
                           const EpisodeArtifactOptions& options = {});

// Fills results->aggregates and results->thresholds from the episodes, then writes results.json, summary.md, a
// success-vs-difficulty plot per terrain type with two or more difficulties and report.html (its replays from
// `replay`). Every file is written atomically.
void WriteResultsDirectory(const std::string& dir, Results* results, const ReplaySources& replay = {});

}  // namespace locobench::reports
