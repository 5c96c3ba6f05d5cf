#include "reports/plot_canvas.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/error.h"
#include "common/output_file.h"

namespace locobench::reports::plot {
namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kTickScale = 0.42;
constexpr double kLabelScale = 0.5;
constexpr double kTitleScale = 0.58;
constexpr int kShift = 4;  // sub-pixel bits for cv::line
constexpr double kSub = 1 << kShift;

cv::Point Sub(const cv::Point2d& p) { return {static_cast<int>(std::lround(p.x * kSub)), static_cast<int>(std::lround(p.y * kSub))}; }

// A segment clipped to the plotting rectangle, anti-aliased at sub-pixel precision.
void Segment(cv::Mat& img, const cv::Rect& clip, cv::Point2d a, cv::Point2d b, const cv::Scalar& color, int thickness) {
  cv::Point pa = Sub(a), pb = Sub(b);
  const cv::Rect clip_sub(clip.x * static_cast<int>(kSub), clip.y * static_cast<int>(kSub),
                          clip.width * static_cast<int>(kSub), clip.height * static_cast<int>(kSub));
  if (!cv::clipLine(clip_sub, pa, pb)) return;
  cv::line(img, pa, pb, color, thickness, cv::LINE_AA, kShift);
}

// A polyline of pixel points, solid or dashed (10 px on, 6 px off, continued across vertices).
void Polyline(cv::Mat& img, const cv::Rect& clip, const std::vector<cv::Point2d>& pts, const cv::Scalar& color,
              int thickness, LineStyle style) {
  if (style == LineStyle::kNone || pts.size() < 2) return;
  if (style == LineStyle::kSolid) {
    for (size_t i = 1; i < pts.size(); ++i) Segment(img, clip, pts[i - 1], pts[i], color, thickness);
    return;
  }
  constexpr double kOn = 10.0, kOff = 6.0;
  double phase = 0.0;  // distance into the current on+off period
  for (size_t i = 1; i < pts.size(); ++i) {
    const cv::Point2d d = pts[i] - pts[i - 1];
    const double len = std::hypot(d.x, d.y);
    double s = 0.0;
    while (s < len) {
      const bool on = phase < kOn;
      const double run = std::min(len - s, on ? kOn - phase : kOn + kOff - phase);
      if (on) Segment(img, clip, pts[i - 1] + d * (s / len), pts[i - 1] + d * ((s + run) / len), color, thickness);
      s += run;
      phase = std::fmod(phase + run, kOn + kOff);
    }
  }
}

}  // namespace

cv::Scalar PaletteColor(int i) {
  // Okabe–Ito: blue, vermillion, bluish green, orange, reddish purple, sky blue, yellow, black (as BGR).
  static const cv::Scalar kColors[] = {{178, 114, 0},  {0, 94, 213},   {115, 158, 0}, {0, 159, 230},
                                       {167, 121, 204}, {233, 180, 86}, {66, 228, 240}, {0, 0, 0}};
  return kColors[static_cast<size_t>(i) % (sizeof(kColors) / sizeof(kColors[0]))];
}

Ticks NiceTicks(double lo, double hi, int target) {
  Ticks t;
  if (!(hi > lo)) hi = lo + 1.0;
  const double raw = (hi - lo) / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / mag;
  t.step = (norm < 1.5 ? 1.0 : norm < 3.0 ? 2.0 : norm < 7.0 ? 5.0 : 10.0) * mag;
  const double first = std::ceil(lo / t.step - 1e-9) * t.step;
  for (double v = first; v <= hi + t.step * 1e-9; v += t.step) t.values.push_back(std::abs(v) < t.step * 1e-9 ? 0.0 : v);
  return t;
}

std::string FormatTick(double value, double step) {
  const int decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(step) - 1e-9)), 0, 6);
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, value);
  return buf;
}

Range AutoRange(const std::vector<const std::vector<double>*>& columns, bool widen_to_ticks) {
  double lo = INFINITY, hi = -INFINITY;
  for (const std::vector<double>* c : columns) {
    for (double v : *c) {
      if (!std::isfinite(v)) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (!std::isfinite(lo)) return {0.0, 1.0};
  if (hi - lo < 1e-9 * std::max(1.0, std::abs(lo))) {  // flat data: give it a visible band
    const double pad = std::max(0.1, 0.1 * std::abs(lo));
    lo -= pad;
    hi += pad;
  } else {
    const double pad = 0.05 * (hi - lo);
    lo -= pad;
    hi += pad;
  }
  if (!widen_to_ticks) return {lo, hi};
  const Ticks t = NiceTicks(lo, hi);
  return {std::floor(lo / t.step + 1e-9) * t.step, std::ceil(hi / t.step - 1e-9) * t.step};
}

cv::Point2d Axes::ToPixel(double x, double y) const {
  return {plot_px.x + (x - x0) / (x1 - x0) * plot_px.width, plot_px.y + plot_px.height - (y - y0) / (y1 - y0) * plot_px.height};
}

cv::Rect PlotRectIn(const cv::Rect& area) {
  constexpr int kLeft = 78, kRight = 18, kTop = 32, kBottom = 50;
  return {area.x + kLeft, area.y + kTop, std::max(10, area.width - kLeft - kRight),
          std::max(10, area.height - kTop - kBottom)};
}

void PutText(cv::Mat& img, const std::string& text, cv::Point anchor, double scale, const cv::Scalar& color,
             Align align, int thickness) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, scale, thickness, &baseline);
  if (align == Align::kCenter) anchor.x -= size.width / 2;
  if (align == Align::kRight) anchor.x -= size.width;
  cv::putText(img, text, anchor, kFont, scale, color, thickness, cv::LINE_AA);
}

void PutTextVertical(cv::Mat& img, const std::string& text, cv::Point centre, double scale, const cv::Scalar& color) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, scale, 1, &baseline);
  cv::Mat patch(size.height + baseline + 4, size.width + 4, img.type(), kWhite);
  cv::putText(patch, text, {2, size.height + 2}, kFont, scale, color, 1, cv::LINE_AA);
  cv::Mat rotated;
  cv::rotate(patch, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
  cv::Rect dst(centre.x - rotated.cols / 2, centre.y - rotated.rows / 2, rotated.cols, rotated.rows);
  dst &= cv::Rect(0, 0, img.cols, img.rows);
  if (dst.area() == 0) return;
  // Darken only: keeps whatever is under the patch's white background.
  cv::Mat target = img(dst);
  cv::min(target, rotated(cv::Rect(dst.x - (centre.x - rotated.cols / 2), dst.y - (centre.y - rotated.rows / 2),
                                   dst.width, dst.height)),
          target);
}

Axes DrawAxes(cv::Mat& img, const cv::Rect& plot_px, const std::string& title, const std::string& x_label,
              const std::string& y_label, Range x, Range y) {
  LOCO_DEMAND(x.second > x.first && y.second > y.first, "DrawAxes: empty range");
  Axes axes{plot_px, x.first, x.second, y.first, y.second};
  const Ticks xt = NiceTicks(x.first, x.second, std::max(3, plot_px.width / 90));
  const Ticks yt = NiceTicks(y.first, y.second, std::max(3, plot_px.height / 45));
  const int left = plot_px.x, right = plot_px.x + plot_px.width, top = plot_px.y, bottom = plot_px.y + plot_px.height;
  for (double v : xt.values) {
    const int px = static_cast<int>(std::lround(axes.ToPixel(v, y.first).x));
    cv::line(img, {px, top}, {px, bottom}, kGrid, 1);
    cv::line(img, {px, bottom}, {px, bottom + 5}, kBlack, 1);
    PutText(img, FormatTick(v, xt.step), {px, bottom + 19}, kTickScale, kBlack, Align::kCenter);
  }
  for (double v : yt.values) {
    const int py = static_cast<int>(std::lround(axes.ToPixel(x.first, v).y));
    cv::line(img, {left, py}, {right, py}, kGrid, 1);
    cv::line(img, {left - 5, py}, {left, py}, kBlack, 1);
    PutText(img, FormatTick(v, yt.step), {left - 8, py + 5}, kTickScale, kBlack, Align::kRight);
  }
  cv::rectangle(img, plot_px, kBlack, 1);
  PutText(img, x_label, {(left + right) / 2, bottom + 42}, kLabelScale, kBlack, Align::kCenter);
  PutTextVertical(img, y_label, {left - 62, (top + bottom) / 2}, kLabelScale, kBlack);
  PutText(img, title, {(left + right) / 2, top - 10}, kTitleScale, kBlack, Align::kCenter, 1);
  return axes;
}

void DrawSeries(cv::Mat& img, const Axes& axes, const Series& s) {
  const size_t n = std::min(s.x.size(), s.y.size());
  std::vector<cv::Point2d> run;
  const auto flush = [&]() {
    Polyline(img, axes.plot_px, run, s.color, s.thickness, s.line);
    run.clear();
  };
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
      flush();
      continue;
    }
    run.push_back(axes.ToPixel(s.x[i], s.y[i]));
  }
  flush();
  const bool bars = s.err_low.size() == n && s.err_high.size() == n;
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
    const cv::Point2d p = axes.ToPixel(s.x[i], s.y[i]);
    if (bars && std::isfinite(s.err_low[i]) && std::isfinite(s.err_high[i])) {
      const cv::Point2d lo = axes.ToPixel(s.x[i], s.err_low[i]), hi = axes.ToPixel(s.x[i], s.err_high[i]);
      Segment(img, axes.plot_px, lo, hi, s.color, 1);
      Segment(img, axes.plot_px, lo - cv::Point2d(5, 0), lo + cv::Point2d(5, 0), s.color, 1);
      Segment(img, axes.plot_px, hi - cv::Point2d(5, 0), hi + cv::Point2d(5, 0), s.color, 1);
    }
    if (s.markers && axes.plot_px.contains(cv::Point(static_cast<int>(p.x), static_cast<int>(p.y)))) {
      cv::circle(img, Sub(p), static_cast<int>(4 * kSub), s.color, cv::FILLED, cv::LINE_AA, kShift);
    }
  }
}

void DrawVLine(cv::Mat& img, const Axes& axes, double x, const cv::Scalar& color) {
  Polyline(img, axes.plot_px, {axes.ToPixel(x, axes.y0), axes.ToPixel(x, axes.y1)}, color, 1, LineStyle::kDashed);
}

void ShadeXSpan(cv::Mat& img, const Axes& axes, double x0, double x1, const cv::Scalar& color) {
  const int a = static_cast<int>(std::floor(axes.ToPixel(x0, axes.y0).x));
  const int b = static_cast<int>(std::ceil(axes.ToPixel(x1, axes.y0).x));
  cv::Rect band(std::min(a, b), axes.plot_px.y + 1, std::abs(b - a), axes.plot_px.height - 1);
  band &= axes.plot_px;
  if (band.area() > 0) img(band).setTo(color);
}

void DrawHLine(cv::Mat& img, const Axes& axes, const HLine& line) {
  const cv::Point2d a = axes.ToPixel(axes.x0, line.y), b = axes.ToPixel(axes.x1, line.y);
  Polyline(img, axes.plot_px, {a, b}, line.color, 1, LineStyle::kDashed);
  if (!line.label.empty()) {
    PutText(img, line.label, {axes.plot_px.x + axes.plot_px.width - 6, static_cast<int>(a.y) - 5}, kTickScale,
            line.color, Align::kRight);
  }
}

namespace {

constexpr int kLegendSample = 28, kLegendPad = 7;

// A legend entry's sample line (or marker) starting at `sample_left`, its label after it.
void DrawLegendEntry(cv::Mat& img, const cv::Rect& clip, const LegendEntry& e, cv::Point sample_left) {
  const cv::Point2d a(sample_left.x, sample_left.y), b(sample_left.x + kLegendSample, sample_left.y);
  if (e.line != LineStyle::kNone) Polyline(img, clip, {a, b}, e.color, e.thickness, e.line);
  if (e.markers)
    cv::circle(img, Sub((a + b) * 0.5), static_cast<int>(4 * kSub), e.color, cv::FILLED, cv::LINE_AA, kShift);
  PutText(img, e.label, {sample_left.x + kLegendSample + kLegendPad, sample_left.y + 5}, kTickScale, kBlack);
}

}  // namespace

void DrawLegend(cv::Mat& img, const Axes& axes, const std::vector<LegendEntry>& entries,
                const std::vector<cv::Point2d>& avoid) {
  if (entries.empty()) return;
  int width = 0, baseline = 0;
  for (const LegendEntry& e : entries) {
    width = std::max(width, cv::getTextSize(e.label, kFont, kTickScale, 1, &baseline).width);
  }
  constexpr int kRow = 18, kSample = kLegendSample, kPad = kLegendPad, kInset = 6;
  const int box_w = width + kSample + 3 * kPad, box_h = static_cast<int>(entries.size()) * kRow + kPad;
  const cv::Rect& p = axes.plot_px;
  const int left = p.x + kInset, right = p.x + p.width - box_w - kInset, centre_x = p.x + (p.width - box_w) / 2;
  const int top = p.y + kInset, bottom = p.y + p.height - box_h - kInset, middle_y = p.y + (p.height - box_h) / 2;
  const cv::Rect candidates[] = {{right, top, box_w, box_h},      {left, top, box_w, box_h},
                                 {right, bottom, box_w, box_h},   {left, bottom, box_w, box_h},
                                 {centre_x, top, box_w, box_h},   {centre_x, bottom, box_w, box_h},
                                 {right, middle_y, box_w, box_h}, {left, middle_y, box_w, box_h}};
  cv::Rect box = candidates[0];
  long best = -1;
  for (const cv::Rect& c : candidates) {
    long covered = 0;
    for (const cv::Point2d& q : avoid) covered += c.contains(cv::Point(static_cast<int>(q.x), static_cast<int>(q.y)));
    if (best < 0 || covered < best) {
      best = covered;
      box = c;
    }
  }
  cv::rectangle(img, box, kWhite, cv::FILLED);
  cv::rectangle(img, box, kGray, 1);
  for (size_t i = 0; i < entries.size(); ++i) {
    DrawLegendEntry(img, box, entries[i], {box.x + kPad, box.y + kPad + static_cast<int>(i) * kRow + kRow / 2 - 2});
  }
}

namespace {

constexpr int kLegendRowHeight = 22, kLegendGap = 26;

int LegendEntryWidth(const LegendEntry& e) {
  int baseline = 0;
  return kLegendSample + kLegendPad + cv::getTextSize(e.label, kFont, kTickScale, 1, &baseline).width + kLegendGap;
}

// Entries per row, wrapped to `width`.
std::vector<std::vector<const LegendEntry*>> LegendRows(const std::vector<LegendEntry>& entries, int width) {
  std::vector<std::vector<const LegendEntry*>> rows(1);
  int x = 0;
  for (const LegendEntry& e : entries) {
    const int w = LegendEntryWidth(e);
    if (x > 0 && x + w > width) {
      rows.emplace_back();
      x = 0;
    }
    rows.back().push_back(&e);
    x += w;
  }
  return rows;
}

}  // namespace

int LegendRowsHeight(const std::vector<LegendEntry>& entries, int width) {
  return entries.empty() ? 0 : static_cast<int>(LegendRows(entries, width).size()) * kLegendRowHeight + 8;
}

void DrawLegendRows(cv::Mat& img, const cv::Rect& area, const std::vector<LegendEntry>& entries) {
  if (entries.empty()) return;
  const auto rows = LegendRows(entries, area.width);
  for (size_t r = 0; r < rows.size(); ++r) {
    int x = area.x;
    const int y = area.y + 4 + static_cast<int>(r) * kLegendRowHeight + kLegendRowHeight / 2;
    for (const LegendEntry* e : rows[r]) {
      DrawLegendEntry(img, area, *e, {x, y});
      x += LegendEntryWidth(*e);
    }
  }
}

Axes DrawPanel(cv::Mat& img, const cv::Rect& area, const Panel& panel) {
  std::vector<const std::vector<double>*> xs, ys;
  std::vector<double> hline_ys;
  for (const Series& s : panel.series) {
    xs.push_back(&s.x);
    ys.push_back(&s.y);
    ys.push_back(&s.err_low);
    ys.push_back(&s.err_high);
  }
  for (const HLine& h : panel.hlines) hline_ys.push_back(h.y);
  ys.push_back(&hline_ys);
  const Range xr = panel.x_range ? *panel.x_range : AutoRange(xs, false);
  const Range yr = panel.y_range ? *panel.y_range : AutoRange(ys, true);
  const Axes axes = DrawAxes(img, PlotRectIn(area), panel.title, panel.x_label, panel.y_label, xr, yr);
  if (panel.underlay) {
    panel.underlay(img, axes);
    cv::rectangle(img, axes.plot_px, kBlack, 1);  // shading may have covered the frame
  }
  for (const HLine& h : panel.hlines) DrawHLine(img, axes, h);
  for (const Series& s : panel.series) DrawSeries(img, axes, s);
  if (panel.legend) {
    // Where ink is: points along every drawn line and error bar (every 4 px), so the legend avoids lines too.
    std::vector<cv::Point2d> data_px;
    const auto along = [&data_px](cv::Point2d a, cv::Point2d b) {
      const int steps = std::max(1, static_cast<int>(std::hypot(b.x - a.x, b.y - a.y) / 4.0));
      for (int k = 0; k <= steps; ++k) data_px.push_back(a + (b - a) * (static_cast<double>(k) / steps));
    };
    for (const Series& s : panel.series) {
      const size_t n = std::min(s.x.size(), s.y.size());
      for (size_t i = 0; i < n; ++i) {
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
        const cv::Point2d q = axes.ToPixel(s.x[i], s.y[i]);
        data_px.push_back(q);
        if (s.line != LineStyle::kNone && i + 1 < n && std::isfinite(s.x[i + 1]) && std::isfinite(s.y[i + 1])) {
          along(q, axes.ToPixel(s.x[i + 1], s.y[i + 1]));
        }
        if (i < s.err_low.size() && i < s.err_high.size() && std::isfinite(s.err_low[i]) && std::isfinite(s.err_high[i])) {
          along(axes.ToPixel(s.x[i], s.err_low[i]), axes.ToPixel(s.x[i], s.err_high[i]));
        }
      }
    }
    std::vector<LegendEntry> entries;
    for (const Series& s : panel.series) {
      if (!s.label.empty()) entries.push_back({s.label, s.color, s.line, s.markers, s.thickness});
    }
    entries.insert(entries.end(), panel.extra_legend.begin(), panel.extra_legend.end());
    DrawLegend(img, axes, entries, data_px);
  }
  return axes;
}

void WritePng(const cv::Mat& img, const std::string& path) {
  std::vector<uchar> bytes;
  // zlib level 6 with its default strategy instead of OpenCV's defaults (level 1, run-length strategy): plots are
  // flat colours and thin antialiased lines, where that about halves them; level 9 saves 2.5 % more and made the
  // nightly run 1.5× as long (docs/performance.md, "The nightly directory").
  const std::vector<int> params{cv::IMWRITE_PNG_COMPRESSION, 6, cv::IMWRITE_PNG_STRATEGY,
                                cv::IMWRITE_PNG_STRATEGY_DEFAULT};
  if (!cv::imencode(".png", img, bytes, params)) throw InputError(path, "", "PNG encoding failed");
  WriteFileAtomically(path, std::string(bytes.begin(), bytes.end()));
}

}  // namespace locobench::reports::plot
