// A small plotting layer over OpenCV drawing: axes with "nice" ticks, grid, axis labels, titles, polylines (solid,
// dashed), markers, error bars and legends. Internal to reports/ (only .cc files include it), so OpenCV stays a
// private dependency of locobench_reports.
#pragma once

#include <functional>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace locobench::reports::plot {

// Colour-blind-safe categorical palette (Okabe–Ito), BGR.
cv::Scalar PaletteColor(int i);
inline const cv::Scalar kBlack(0, 0, 0), kWhite(255, 255, 255), kGrid(225, 225, 225), kGray(130, 130, 130);

enum class LineStyle { kSolid, kDashed, kNone };

struct Series {
  std::string label;  // legend text; empty: not in the legend
  std::vector<double> x, y;  // non-finite points break the line
  cv::Scalar color = kBlack;
  LineStyle line = LineStyle::kSolid;
  int thickness = 2;
  bool markers = false;
  std::vector<double> err_low, err_high;  // error bar ends in data units (same length as y), or empty
};

struct HLine {
  double y = 0.0;
  std::string label;
  cv::Scalar color = kGray;
};

using Range = std::pair<double, double>;

struct LegendEntry {
  std::string label;
  cv::Scalar color;
  LineStyle line = LineStyle::kSolid;
  bool markers = false;
  int thickness = 2;  // of the sample line (a wide one stands for a shaded band)
};

// The mapping from data to pixels of a drawn set of axes.
struct Axes {
  cv::Rect plot_px;  // the inner plotting rectangle
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  cv::Point2d ToPixel(double x, double y) const;
};

struct Panel {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  std::vector<HLine> hlines;
  std::optional<Range> x_range, y_range;  // fixed ranges; otherwise from the data, widened to whole ticks
  bool legend = true;
  std::vector<LegendEntry> extra_legend;  // entries for things drawn by `underlay`
  // Drawn after the axes and before the series (shading, marker lines).
  std::function<void(cv::Mat&, const Axes&)> underlay;
};

// Tick positions at 1, 2 or 5 × 10^k spacing, about `target` of them, covering [lo, hi].
struct Ticks {
  std::vector<double> values;
  double step = 1.0;
};
Ticks NiceTicks(double lo, double hi, int target = 6);
std::string FormatTick(double value, double step);

// Data range of the panel's series (and error bars, hlines), padded, widened to whole ticks.
Range AutoRange(const std::vector<const std::vector<double>*>& columns, bool widen_to_ticks = true);

// Outer layout of one panel inside `area`: margins for labels around the plotting rectangle.
cv::Rect PlotRectIn(const cv::Rect& area);

// Frame, grid, ticks, tick labels, axis labels and title, for exact data ranges; returns the mapping.
Axes DrawAxes(cv::Mat& img, const cv::Rect& plot_px, const std::string& title, const std::string& x_label,
              const std::string& y_label, Range x, Range y);

void DrawSeries(cv::Mat& img, const Axes& axes, const Series& series);
// Vertical dashed line at data x.
void DrawVLine(cv::Mat& img, const Axes& axes, double x, const cv::Scalar& color);
// Filled band over the whole plot height between data x0 and x1.
void ShadeXSpan(cv::Mat& img, const Axes& axes, double x0, double x1, const cv::Scalar& color);
void DrawHLine(cv::Mat& img, const Axes& axes, const HLine& line);

// Boxed legend in the corner of the plotting rectangle that covers the fewest of `avoid` (pixel positions of the
// data; ties go to top-right, top-left, bottom-right, bottom-left in that order).
void DrawLegend(cv::Mat& img, const Axes& axes, const std::vector<LegendEntry>& entries,
                const std::vector<cv::Point2d>& avoid = {});

// A figure's legend outside its panels: entries side by side in rows that wrap at `area`'s width, drawn from its top
// left; LegendRowsHeight is the height they take (0 for none), to lay the figure out first.
int LegendRowsHeight(const std::vector<LegendEntry>& entries, int width);
void DrawLegendRows(cv::Mat& img, const cv::Rect& area, const std::vector<LegendEntry>& entries);

// Axes + series + hlines + legend of a panel in `area`.
Axes DrawPanel(cv::Mat& img, const cv::Rect& area, const Panel& panel);

enum class Align { kLeft, kCenter, kRight };
void PutText(cv::Mat& img, const std::string& text, cv::Point anchor, double scale, const cv::Scalar& color,
             Align align = Align::kLeft, int thickness = 1);
// Text rotated 90° counter-clockwise (a y-axis label), centred on `centre`.
void PutTextVertical(cv::Mat& img, const std::string& text, cv::Point centre, double scale, const cv::Scalar& color);

// Encodes PNG and writes it atomically. Throws InputError(path, …) on failure.
void WritePng(const cv::Mat& img, const std::string& path);

}  // namespace locobench::reports::plot
