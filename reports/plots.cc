#include "reports/plots.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>

#include "common/error.h"
#include "metrics/foot_contact.h"
#include "reports/aggregation.h"
#include "reports/plot_canvas.h"
#include "reports/summary_md.h"

namespace locobench::reports {
namespace {

using plot::Axes;
using plot::LineStyle;
using plot::Panel;
using plot::Series;

constexpr int kFigureTitleHeight = 36;
constexpr int kLegendLeft = 70;  // figure legends start at the panels' left axis

Series Line(std::string label, std::vector<double> x, std::vector<double> y, const cv::Scalar& color, LineStyle style,
            int thickness) {
  Series s;
  s.label = std::move(label);
  s.x = std::move(x);
  s.y = std::move(y);
  s.color = color;
  s.line = style;
  s.thickness = thickness;
  return s;
}

void RequireColumns(const Trace& trace, const std::vector<std::string>& names, const std::string& png_path) {
  for (const std::string& n : names) {
    if (!trace.Has(n)) throw InputError(png_path, n, "trace column missing");
  }
  if (trace.rows.empty()) throw InputError(png_path, "", "trace has no samples");
}

cv::Mat BlankFigure(int width, int height, const std::string& title) {
  cv::Mat img(height, width, CV_8UC3, plot::kWhite);
  plot::PutText(img, title, {width / 2, 25}, 0.7, plot::kBlack, plot::Align::kCenter, 2);
  return img;
}

// Times at which the command segment changes (for vertical marker lines).
std::vector<double> SegmentChangeTimes(const Trace& trace) {
  std::vector<double> out;
  if (!trace.Has("segment")) return out;
  const std::vector<double> t = trace.Column("time_s"), seg = trace.Column("segment");
  for (size_t i = 1; i < t.size(); ++i) {
    if (seg[i] != seg[i - 1]) out.push_back(t[i]);
  }
  return out;
}

}  // namespace

void PlotVelocityTracking(const Trace& trace, const std::string& title, const std::string& png_path) {
  RequireColumns(trace,
                 {"time_s", "cmd_vx_mps", "cmd_vy_mps", "cmd_yaw_rate_radps", "vx_mps", "vy_mps", "yaw_rate_radps"},
                 png_path);
  constexpr int kWidth = 1100, kPanelHeight = 290;
  const std::vector<double> t = trace.Column("time_s");
  const std::vector<double> changes = SegmentChangeTimes(trace);
  std::vector<plot::LegendEntry> legend{{"measured", plot::PaletteColor(0), LineStyle::kSolid, false, 2},
                                        {"commanded", plot::PaletteColor(1), LineStyle::kDashed, false, 2}};
  if (!changes.empty()) legend.push_back({"command change", plot::kGray, LineStyle::kDashed, false, 1});
  const int legend_height = plot::LegendRowsHeight(legend, kWidth - 2 * kLegendLeft);
  const int top = kFigureTitleHeight + legend_height;
  cv::Mat img = BlankFigure(kWidth, top + 3 * kPanelHeight, title);
  plot::DrawLegendRows(img, cv::Rect(kLegendLeft, kFigureTitleHeight, kWidth - 2 * kLegendLeft, legend_height), legend);
  struct Row {
    const char* cmd;
    const char* meas;
    const char* name;
    const char* y_label;
  };
  const Row rows[] = {{"cmd_vx_mps", "vx_mps", "forward velocity vx", "vx [m/s]"},
                      {"cmd_vy_mps", "vy_mps", "lateral velocity vy", "vy [m/s]"},
                      {"cmd_yaw_rate_radps", "yaw_rate_radps", "yaw rate", "yaw rate [rad/s]"}};
  for (int k = 0; k < 3; ++k) {
    Panel p;
    p.title = rows[k].name;
    p.x_label = "time [s]";
    p.y_label = rows[k].y_label;
    p.legend = false;
    p.series.push_back(Line("", t, trace.Column(rows[k].meas), plot::PaletteColor(0), LineStyle::kSolid, 2));
    p.series.push_back(Line("", t, trace.Column(rows[k].cmd), plot::PaletteColor(1), LineStyle::kDashed, 2));
    if (!changes.empty()) {
      p.underlay = [changes](cv::Mat& m, const Axes& a) {
        for (double x : changes) plot::DrawVLine(m, a, x, plot::kGray);
      };
    }
    plot::DrawPanel(img, cv::Rect(0, top + k * kPanelHeight, kWidth, kPanelHeight), p);
  }
  plot::WritePng(img, png_path);
}

namespace {

// The terrain a foot stands on: under its sole where the trace has it, else under the foot frame (older traces).
std::string FootGroundColumn(const Trace& trace, const std::string& foot) {
  return trace.Has(foot + "_sole_ground_m") ? foot + "_sole_ground_m" : foot + "_terrain_m";
}
std::string FootHeightColumn(const Trace& trace, const std::string& foot) {
  return trace.Has(foot + "_sole_z_m") ? foot + "_sole_z_m" : foot + "_z_m";
}

// Samples of `t` inside [lo, hi] (indices), one more on each side so lines reach the edges.
std::pair<size_t, size_t> SampleSpan(const std::vector<double>& t, double lo, double hi) {
  size_t first = 0, last = t.size();
  while (first < t.size() && t[first] < lo) ++first;
  while (last > first && t[last - 1] > hi) --last;
  return {first > 0 ? first - 1 : 0, std::min(t.size(), last + 1)};
}

std::vector<double> Slice(const std::vector<double>& v, std::pair<size_t, size_t> span) {
  return {v.begin() + static_cast<std::ptrdiff_t>(span.first), v.begin() + static_cast<std::ptrdiff_t>(span.second)};
}

}  // namespace

std::pair<double, double> DefaultFootPlotWindow(const Trace& trace) {
  constexpr double kRiserM = 0.02, kBeforeS = 1.0, kAfterS = 1.5, kSettleS = 1.0;
  const std::vector<double> t = trace.Column("time_s");
  if (t.empty()) return {0.0, 0.0};
  const double t0 = t.front(), t1 = t.back();
  double riser_s = INFINITY;
  for (std::string_view f : metrics::kFootNames) {
    const std::vector<double> ground = trace.Column(FootGroundColumn(trace, std::string(f)));
    for (size_t i = 1; i < ground.size() && t[i] < riser_s; ++i) {
      if (std::abs(ground[i] - ground.front()) > kRiserM) riser_s = t[i];
    }
  }
  double lo = std::isfinite(riser_s) ? riser_s - kBeforeS : t0 + kSettleS;
  lo = std::clamp(lo, t0, t1);
  const double hi = std::min(t1, lo + kBeforeS + kAfterS);
  if (hi - lo < 0.5 * (kBeforeS + kAfterS)) return {std::max(t0, hi - (kBeforeS + kAfterS)), hi};
  return {lo, hi};
}

void PlotFootHeights(const Trace& trace, const std::string& title, const std::string& png_path,
                     const FootPlotOptions& options) {
  std::vector<std::string> needed{"time_s"};
  for (std::string_view f : metrics::kFootNames) {
    needed.push_back(std::string(f) + "_z_m");
    needed.push_back(std::string(f) + "_terrain_m");
  }
  RequireColumns(trace, needed, png_path);
  const std::pair<double, double> window = options.window_s ? *options.window_s : DefaultFootPlotWindow(trace);
  if (!(window.second > window.first)) {
    throw InputError(png_path, "window_s", "the window must be an interval of positive length");
  }
  constexpr int kWholeWidth = 840, kWindowWidth = 560, kRowHeight = 250;
  const std::vector<double> t = trace.Column("time_s");
  const cv::Scalar kStanceShade(238, 226, 214);  // light blue-gray
  const cv::Scalar kEndColor(0, 0, 200);         // red
  const bool sole = trace.Has("FL_sole_z_m");
  std::vector<plot::LegendEntry> legend{
      {sole ? "terrain under the sole" : "terrain under the foot", plot::kGray, LineStyle::kSolid, false, 2},
      {sole ? "sole (foot sphere bottom)" : "foot frame z", plot::PaletteColor(0), LineStyle::kSolid, false, 2}};
  const bool has_force = trace.Has("FL_force_N");
  if (has_force) legend.push_back({"stance (contact > 1 N)", kStanceShade, LineStyle::kSolid, false, 10});
  if (options.end_time_s) legend.push_back({options.end_label, kEndColor, LineStyle::kSolid, false, 2});
  legend.push_back(
      {"window on the right: " + FormatSignificant(window.first, 3) + "-" + FormatSignificant(window.second, 3) + " s",
       plot::kBlack, LineStyle::kDashed, false, 1});
  const int legend_height = plot::LegendRowsHeight(legend, kWholeWidth + kWindowWidth - kLegendLeft);
  const int top = kFigureTitleHeight + legend_height;
  cv::Mat img = BlankFigure(kWholeWidth + kWindowWidth, top + 4 * kRowHeight, title);
  plot::DrawLegendRows(img, cv::Rect(kLegendLeft, kFigureTitleHeight, img.cols - kLegendLeft, legend_height), legend);

  for (int f = 0; f < 4; ++f) {
    const std::string foot(metrics::kFootNames[static_cast<size_t>(f)]);
    const std::vector<double> ground = trace.Column(FootGroundColumn(trace, foot));
    const std::vector<double> height = trace.Column(FootHeightColumn(trace, foot));
    const std::vector<double> force = has_force ? trace.Column(foot + "_force_N") : std::vector<double>{};
    for (int part = 0; part < 2; ++part) {
      const bool whole = part == 0;
      const std::pair<size_t, size_t> span =
          whole ? std::pair<size_t, size_t>{0, t.size()} : SampleSpan(t, window.first, window.second);
      const std::vector<double> ts = Slice(t, span);
      Panel p;
      p.title = foot + (whole ? " foot, whole episode" : " foot, window");
      p.x_label = "time [s]";
      p.y_label = "height [m]";
      p.legend = false;
      if (!whole) p.x_range = plot::Range{window.first, window.second};
      p.series.push_back(Line("", ts, Slice(ground, span), plot::kGray, LineStyle::kSolid, 2));
      p.series.push_back(Line("", ts, Slice(height, span), plot::PaletteColor(0), LineStyle::kSolid, 2));
      const std::vector<double> fs = has_force ? Slice(force, span) : std::vector<double>{};
      const std::optional<double> end = options.end_time_s;
      p.underlay = [ts, fs, kStanceShade, end, kEndColor, whole, window](cv::Mat& m, const Axes& a) {
        // One band per sample in contact, reaching to the next sample time.
        for (size_t i = 0; i + 1 < fs.size(); ++i) {
          if (fs[i] > metrics::kContactForceThresholdN) plot::ShadeXSpan(m, a, ts[i], ts[i + 1], kStanceShade);
        }
        if (whole) {
          plot::DrawVLine(m, a, window.first, plot::kBlack);
          plot::DrawVLine(m, a, window.second, plot::kBlack);
        }
        if (end && *end >= a.x0 && *end <= a.x1) {
          const cv::Point2d top = a.ToPixel(*end, a.y1), bottom = a.ToPixel(*end, a.y0);
          cv::line(m, top, bottom, kEndColor, 2, cv::LINE_AA);
        }
      };
      const int x = whole ? 0 : kWholeWidth;
      plot::DrawPanel(img, cv::Rect(x, top + f * kRowHeight, whole ? kWholeWidth : kWindowWidth, kRowHeight), p);
    }
  }
  plot::WritePng(img, png_path);
}

namespace {

// What the difficulty axis means physically: "; step_height_m = 0.05 + 0.18·d" for a linear map (every shipped
// type's), else the swept range "; step_height_m 0.05 … 0.23".
std::string SweptParamsNote(const std::vector<AggregateRow>& aggregates, const std::string& terrain_type) {
  std::string note;
  for (const std::string& name : SweptParams(aggregates, terrain_type)) {
    const std::map<double, double> by_difficulty = ParamByDifficulty(aggregates, terrain_type, name);
    const auto [d0, v0] = *by_difficulty.begin();
    const auto [d1, v1] = *by_difficulty.rbegin();
    const double slope = (v1 - v0) / (d1 - d0), offset = v0 - slope * d0;
    bool linear = true;
    for (const auto& [d, v] : by_difficulty)
      linear = linear && std::abs(offset + slope * d - v) <= 1e-9 * (1 + std::abs(v));
    note += "; " + name +
            (linear ? " = " + FormatSignificant(offset, 3) + (slope < 0 ? " - " : " + ") +
                          FormatSignificant(std::abs(slope), 3) + " d"
                    : " " + FormatSignificant(v0, 3) + " ... " + FormatSignificant(v1, 3));
  }
  return note;
}

}  // namespace

void PlotSuccessVsDifficulty(const std::vector<AggregateRow>& aggregates, const std::vector<ThresholdRow>& thresholds,
                             const std::string& terrain_type, const std::string& command, const std::string& png_path,
                             const std::string& axis) {
  const bool on_difficulty = axis == "difficulty";
  const auto member = [&](const AggregateRow& a) {
    return a.key.terrain_type == terrain_type && (command.empty() || a.key.command == command) &&
           (on_difficulty ? a.key.sweep.empty() : a.key.sweep.parameter == axis);
  };
  // Curves keyed by label (CurveOf), points in axis order.
  std::set<std::string> commands;
  std::set<double> difficulties, xs;
  for (const AggregateRow& a : aggregates) {
    if (!member(a)) continue;
    commands.insert(a.key.command);
    difficulties.insert(a.key.difficulty);
    xs.insert(AxisValue(a.key));
  }
  std::map<std::string, std::vector<const AggregateRow*>> curves;
  std::map<std::string, CurveKey> curve_keys;
  for (const auto& [key, rows] : Curves(aggregates)) {
    if (!member(*rows.front())) continue;
    std::string label = key.robot + " / " + key.policy;
    if (commands.size() > 1) label += " / " + key.command;
    if (!on_difficulty && difficulties.size() > 1) label += " / d " + FormatSignificant(key.at_difficulty, 2);
    curves[label] = rows;
    curve_keys[label] = key;
  }
  if (curves.empty()) {
    throw InputError(png_path, "aggregates", "no rows for terrain type \"" + terrain_type + "\" on axis " + axis);
  }
  // The axis: difficulty spans [0, 1]; a parameter its tested values, with a margin.
  const double x_min = on_difficulty ? 0.0 : *xs.begin(), x_max = on_difficulty ? 1.0 : *xs.rbegin();
  const double margin = 0.04 * std::max(x_max - x_min, 1e-9);

  constexpr int kWidth = 1000, kHeight = 620;
  const std::string title = "success rate vs " + axis + ": " + terrain_type + (command.empty() ? "" : ", " + command);
  Panel p;
  p.legend = false;  // a legend row above the panel instead, off the data
  p.title = "95 % Wilson intervals";
  p.x_label = on_difficulty ? "terrain difficulty d [0-1]" + SweptParamsNote(aggregates, terrain_type)
                            : axis + (HarderWhenLower(axis) ? " (harder to the left)" : "");
  p.y_label = "success rate";
  p.x_range = plot::Range{x_min - margin, x_max + margin};
  p.y_range = plot::Range{0.0, 1.0};
  p.hlines.push_back({0.5, "50 %", plot::kGray});
  int k = 0;
  std::vector<std::pair<const ThresholdRow*, cv::Scalar>> marks;
  for (auto& [label, rows] : curves) {
    Series s;
    s.label = label;
    s.color = plot::PaletteColor(k);
    s.markers = true;
    // Curves side by side at each difficulty (dodge) so their interval bars stay apart.
    const double dodge = (k - (static_cast<double>(curves.size()) - 1.0) / 2.0) * 0.15 * margin;
    for (const AggregateRow* a : rows) {
      const auto val = [](const std::optional<double>& v) { return v ? *v : std::nan(""); };
      s.x.push_back(AxisValue(a->key) + dodge);
      s.y.push_back(val(a->success_rate.rate));
      s.err_low.push_back(val(a->success_rate.lower));
      s.err_high.push_back(val(a->success_rate.upper));
    }
    for (const ThresholdRow& t : thresholds) {
      if (CurveOf(t) == curve_keys.at(label)) marks.push_back({&t, s.color});
    }
    p.series.push_back(std::move(s));
    ++k;
  }
  if (!marks.empty()) {
    p.underlay = [marks](cv::Mat& m, const Axes& a) {
      // Threshold d* on the 50 % line, with its interval as a thick horizontal bar.
      for (const auto& [t, color] : marks) {
        if (!t->threshold.difficulty) continue;
        const double lo = t->threshold.lower.value_or(a.x0), hi = t->threshold.upper.value_or(a.x1);
        const cv::Point2d pl = a.ToPixel(lo, t->threshold.level), ph = a.ToPixel(hi, t->threshold.level);
        cv::line(m, pl, ph, color * 0.35 + cv::Scalar(166, 166, 166), 7);
        const cv::Point2d c = a.ToPixel(*t->threshold.difficulty, t->threshold.level);
        const std::vector<cv::Point> diamond{{static_cast<int>(c.x), static_cast<int>(c.y) - 8},
                                             {static_cast<int>(c.x) + 8, static_cast<int>(c.y)},
                                             {static_cast<int>(c.x), static_cast<int>(c.y) + 8},
                                             {static_cast<int>(c.x) - 8, static_cast<int>(c.y)}};
        cv::fillConvexPoly(m, diamond, color, cv::LINE_AA);
      }
    };
  }
  std::vector<plot::LegendEntry> legend;
  for (const Series& series : p.series) legend.push_back({series.label, series.color, LineStyle::kSolid, true, 2});
  if (!marks.empty()) legend.push_back({"50 % threshold and interval", plot::kGray, LineStyle::kSolid, true, 7});
  const int legend_height = plot::LegendRowsHeight(legend, kWidth - 2 * kLegendLeft);
  cv::Mat img = BlankFigure(kWidth, kHeight + legend_height, title);
  plot::DrawLegendRows(img, cv::Rect(kLegendLeft, kFigureTitleHeight, kWidth - 2 * kLegendLeft, legend_height), legend);
  plot::DrawPanel(img, cv::Rect(0, kFigureTitleHeight + legend_height, kWidth, kHeight - kFigureTitleHeight), p);
  plot::WritePng(img, png_path);
}

void PlotTerrainTopView(const HeightGrid& grid, const Trace& trace, const std::string& title,
                        const std::string& png_path) {
  if (grid.nx <= 0 || grid.ny <= 0 || grid.heights_m.size() != static_cast<size_t>(grid.nx) * grid.ny ||
      !(grid.cell_m > 0.0)) {
    throw InputError(png_path, "grid", "height grid is empty or inconsistent (nx * ny != heights)");
  }
  RequireColumns(trace, {"p_WB_x_m", "p_WB_y_m"}, png_path);
  double h_min = INFINITY, h_max = -INFINITY;
  for (double h : grid.heights_m) {
    if (!std::isfinite(h)) continue;
    h_min = std::min(h_min, h);
    h_max = std::max(h_max, h);
  }
  if (!std::isfinite(h_min)) h_min = h_max = 0.0;
  if (h_max - h_min < 1e-6) {  // flat: a band around the level so the colour bar has a scale
    h_min -= 0.05;
    h_max += 0.05;
  }

  // Equal axis scales: the plot is as wide as the space left of the colour bar allows (at most kMaxPlotHeight
  // tall), and the figure's height follows from the grid's aspect ratio.
  constexpr int kWidth = 1000, kMaxPlotHeight = 800, kColorbarSpace = 110;
  const cv::Scalar kStart(115, 158, 0), kEnd(0, 94, 213);
  const std::vector<plot::LegendEntry> legend{{"base path", plot::kBlack, LineStyle::kSolid, false, 2},
                                              {"start", kStart, LineStyle::kNone, true, 2},
                                              {"end", kEnd, LineStyle::kNone, true, 2}};
  const int legend_height = plot::LegendRowsHeight(legend, kWidth - 2 * kLegendLeft);
  const int top = kFigureTitleHeight + legend_height;
  const cv::Rect layout = plot::PlotRectIn(cv::Rect(0, top, kWidth - kColorbarSpace, 1000));
  const int margin_y = layout.y, margin_below = 1000 + top - layout.y - layout.height;
  const double sx = grid.size_x_m(), sy = grid.size_y_m();
  const double px_per_m = std::min(layout.width / sx, kMaxPlotHeight / sy);
  const cv::Rect plot_px(layout.x, margin_y, std::max(10, static_cast<int>(sx * px_per_m)),
                         std::max(10, static_cast<int>(sy * px_per_m)));
  cv::Mat img = BlankFigure(kWidth, margin_y + plot_px.height + margin_below, title);
  const Axes axes = plot::DrawAxes(img, plot_px, "heightfield and base path (top view)", "x [m]", "y [m]",
                                   {grid.origin_W.x(), grid.origin_W.x() + sx}, {grid.origin_W.y(), grid.origin_W.y() + sy});

  // Heights → 8-bit → viridis; image row 0 is the top, world y grows upward, hence the flip.
  cv::Mat levels(grid.ny, grid.nx, CV_8UC1);
  for (int iy = 0; iy < grid.ny; ++iy) {
    for (int ix = 0; ix < grid.nx; ++ix) {
      const double h = grid.At(ix, iy);
      const double u = std::isfinite(h) ? (h - h_min) / (h_max - h_min) : 0.0;
      levels.at<uchar>(grid.ny - 1 - iy, ix) = static_cast<uchar>(std::clamp(std::lround(u * 255.0), 0L, 255L));
    }
  }
  cv::Mat colored, scaled;
  cv::applyColorMap(levels, colored, cv::COLORMAP_VIRIDIS);
  cv::resize(colored, scaled, plot_px.size(), 0, 0, cv::INTER_NEAREST);
  scaled.copyTo(img(plot_px));
  cv::rectangle(img, plot_px, plot::kBlack, 1);

  // Colour bar with its own ticks.
  const cv::Rect bar(plot_px.x + plot_px.width + 22, plot_px.y, 18, plot_px.height);
  cv::Mat ramp(bar.height, 1, CV_8UC1);
  for (int r = 0; r < bar.height; ++r) ramp.at<uchar>(r, 0) = static_cast<uchar>(255 - (255 * r) / std::max(1, bar.height - 1));
  cv::Mat ramp_c, ramp_s;
  cv::applyColorMap(ramp, ramp_c, cv::COLORMAP_VIRIDIS);
  cv::resize(ramp_c, ramp_s, bar.size(), 0, 0, cv::INTER_NEAREST);
  ramp_s.copyTo(img(bar));
  cv::rectangle(img, bar, plot::kBlack, 1);
  const plot::Ticks ht = plot::NiceTicks(h_min, h_max, 6);
  for (double v : ht.values) {
    const int y = bar.y + bar.height - static_cast<int>(std::lround((v - h_min) / (h_max - h_min) * bar.height));
    cv::line(img, {bar.x + bar.width, y}, {bar.x + bar.width + 5, y}, plot::kBlack, 1);
    plot::PutText(img, plot::FormatTick(v, ht.step), {bar.x + bar.width + 8, y + 5}, 0.42, plot::kBlack);
  }
  plot::PutTextVertical(img, "terrain height [m]", {bar.x + bar.width + 62, bar.y + bar.height / 2}, 0.5, plot::kBlack);

  // Base path: a white line with a dark outline reads on every viridis colour.
  const std::vector<double> x = trace.Column("p_WB_x_m"), y = trace.Column("p_WB_y_m");
  const Series outline = Line("", x, y, plot::kBlack, LineStyle::kSolid, 5);
  const Series path = Line("base path", x, y, plot::kWhite, LineStyle::kSolid, 2);
  plot::DrawSeries(img, axes, outline);
  plot::DrawSeries(img, axes, path);
  const auto first = std::find_if(x.begin(), x.end(), [](double v) { return std::isfinite(v); });
  const auto last = std::find_if(x.rbegin(), x.rend(), [](double v) { return std::isfinite(v); });
  if (first != x.end()) {
    const size_t i0 = static_cast<size_t>(first - x.begin());
    const size_t i1 = x.size() - 1 - static_cast<size_t>(last - x.rbegin());
    cv::circle(img, axes.ToPixel(x[i0], y[i0]), 7, kStart, cv::FILLED, cv::LINE_AA);
    cv::circle(img, axes.ToPixel(x[i0], y[i0]), 7, plot::kBlack, 1, cv::LINE_AA);
    const cv::Point2d e = axes.ToPixel(x[i1], y[i1]);
    cv::drawMarker(img, e, plot::kBlack, cv::MARKER_TILTED_CROSS, 18, 5, cv::LINE_AA);
    cv::drawMarker(img, e, kEnd, cv::MARKER_TILTED_CROSS, 16, 3, cv::LINE_AA);
  }
  plot::DrawLegendRows(img, cv::Rect(kLegendLeft, kFigureTitleHeight, kWidth - 2 * kLegendLeft, legend_height), legend);
  plot::WritePng(img, png_path);
}

PngInfo InspectPng(const std::string& png_path) {
  const cv::Mat img = cv::imread(png_path, cv::IMREAD_COLOR);
  if (img.empty()) throw InputError(png_path, "", "missing or not a decodable image");
  PngInfo info;
  info.width = img.cols;
  info.height = img.rows;
  std::set<int> colors;
  for (int r = 0; r < img.rows; ++r) {
    for (int c = 0; c < img.cols; ++c) {
      const cv::Vec3b p = img.at<cv::Vec3b>(r, c);
      if (p[0] != 255 || p[1] != 255 || p[2] != 255) ++info.non_background_pixels;
      if (colors.size() < 4096) colors.insert((p[0] << 16) | (p[1] << 8) | p[2]);
    }
  }
  info.distinct_colors = static_cast<int>(colors.size());
  return info;
}

void PlotLearningCurves(const std::vector<double>& iterations, const std::vector<LearningCurvePanel>& panels,
                        const std::string& title, const std::string& png_path) {
  constexpr int kPanelWidth = 620, kPanelHeight = 300;
  const int rows = static_cast<int>((panels.size() + 1) / 2);
  cv::Mat img = BlankFigure(2 * kPanelWidth, kFigureTitleHeight + std::max(1, rows) * kPanelHeight, title);
  for (size_t k = 0; k < panels.size(); ++k) {
    Panel p;
    p.title = panels[k].title;
    p.x_label = "iteration";
    p.y_label = panels[k].y_label;
    int color = 0;
    for (const auto& [label, values] : panels[k].lines) {
      Series s;
      s.label = panels[k].lines.size() > 1 ? label : "";
      s.x = iterations;
      s.y = values;
      s.color = plot::PaletteColor(color++);
      p.series.push_back(std::move(s));
    }
    p.legend = panels[k].lines.size() > 1;
    plot::DrawPanel(img,
                    cv::Rect(static_cast<int>(k % 2) * kPanelWidth,
                             kFigureTitleHeight + static_cast<int>(k / 2) * kPanelHeight, kPanelWidth, kPanelHeight),
                    p);
  }
  plot::WritePng(img, png_path);
}

}  // namespace locobench::reports
