// The PNG figures of a results directory, drawn with OpenCV (plot_canvas.h): axes, ticks, labels and legends.
// Episode figures read a Trace (trace.h: from a trace CSV or straight from an EpisodeRecord), sweep figures read
// aggregate rows: never the live simulation.
//
// Each function writes one PNG atomically and throws InputError(path, …) when it cannot, or when the input lacks what
// the figure needs (a trace without the columns, no aggregates for the terrain type).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "reports/height_grid.h"
#include "reports/results_model.h"
#include "reports/trace.h"

namespace locobench::reports {

// Commanded (dashed) vs measured (solid) vx, vy and yaw rate over time, three stacked panels (the seed's Fig. 8).
// Command changes are marked with vertical lines.
void PlotVelocityTracking(const Trace& trace, const std::string& title, const std::string& png_path);

// Foot heights, one row per foot (FL, FR, RL, RR): the whole episode on the left and a window of a few gait cycles
// on the right (the seed's Fig. 7). Each panel draws the sole height (the foot sphere's bottom, F_sole_z_m, so that
// stance sits on the ground) and the terrain under the sole (F_sole_ground_m, with no drop at tread edges), with
// stance (contact force > 1 N) shaded; traces without those columns draw F_z_m and F_terrain_m. The legend is a row
// above the panels; dashed lines mark the window on the whole-episode panels; the episode's end (a fall) is a red line.
struct FootPlotOptions {
  std::optional<std::pair<double, double>> window_s;  // [start, end] of the window; empty: DefaultFootPlotWindow
  std::optional<double> end_time_s;                   // marked when set (a fall, a divergence)
  std::string end_label;                              // its legend text, e.g. "fell at 7.30 s: FL_thigh touched …"
};
void PlotFootHeights(const Trace& trace, const std::string& title, const std::string& png_path,
                     const FootPlotOptions& options = {});
// 2.5 s around the first riser: from 1 s before the terrain under any foot first differs from its start by more
// than 2 cm; on level ground, from 1 s after the start (the settle window). Clamped to the episode.
std::pair<double, double> DefaultFootPlotWindow(const Trace& trace);

// Success rate vs difficulty with 95 % Wilson interval bars, one curve per robot × policy, for one terrain type and
// command (empty command: every command, each its own curve). The 50 % level is drawn; thresholds, when given,
// are marked on it. With axis set to a swept parameter: success against that parameter's value instead, from the
// rows of that sweep (one curve per difficulty too when there are several).
void PlotSuccessVsDifficulty(const std::vector<AggregateRow>& aggregates, const std::vector<ThresholdRow>& thresholds,
                             const std::string& terrain_type, const std::string& command, const std::string& png_path,
                             const std::string& axis = "difficulty");

// Top view of a terrain height grid (colour = height, with a colour bar) and the base path (p_WB_x_m, p_WB_y_m of
// the trace) with start and end markers; equal axis scales.
void PlotTerrainTopView(const HeightGrid& grid, const Trace& trace, const std::string& title,
                        const std::string& png_path);

// What a PNG file holds, for tests and sanity checks: size, and pixels that differ from the white background.
// A training run's learning curves (the paper's Fig. 6): one panel per quantity, against the iteration; each line a
// (label, values) pair with one value per iteration (NaN: none at that iteration). Two panels per row.
struct LearningCurvePanel {
  std::string title, y_label;
  std::vector<std::pair<std::string, std::vector<double>>> lines;
};
void PlotLearningCurves(const std::vector<double>& iterations, const std::vector<LearningCurvePanel>& panels,
                        const std::string& title, const std::string& png_path);

struct PngInfo {
  int width = 0;
  int height = 0;
  long non_background_pixels = 0;  // pixels that are not pure white
  int distinct_colors = 0;         // distinct BGR values (capped at 4096)
};
// Throws InputError when the file is missing or not a decodable image.
PngInfo InspectPng(const std::string& png_path);

}  // namespace locobench::reports
