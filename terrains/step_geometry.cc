#include "terrains/step_geometry.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "common/error.h"
#include "terrains/tile_geometry.h"

namespace locobench::terrains {
namespace {

// A coordinate's cell (clamped to the grid), and whether it also touches the cell before (it is on that cell's edge).
struct Slot {
  int cell;
  bool on_lower_edge;
};

Slot Locate(const std::vector<double>& edges, double v) {
  const int cells = static_cast<int>(edges.size()) - 1;
  const int i = static_cast<int>(std::upper_bound(edges.begin() + 1, edges.end() - 1, v) - edges.begin()) - 1;
  // Just below the next edge counts as on it.
  if (i + 1 < cells && edges[static_cast<std::size_t>(i) + 1] - v <= StepGeometry::kEdgeTolerance_m) return {i + 1, true};
  return {i, i > 0 && v - edges[static_cast<std::size_t>(i)] <= StepGeometry::kEdgeTolerance_m};
}

// The edge rule: the highest of the cells the point touches.
double HeightOf(const StepGeometry& s, const Slot& x, const Slot& y) {
  double h = s.height(x.cell, y.cell);
  if (x.on_lower_edge) h = std::max(h, s.height(x.cell - 1, y.cell));
  if (y.on_lower_edge) h = std::max(h, s.height(x.cell, y.cell - 1));
  if (x.on_lower_edge && y.on_lower_edge) h = std::max(h, s.height(x.cell - 1, y.cell - 1));
  return h;
}

// Edge index closest to v (v is one of the values the edges were made from, up to the merge tolerance).
int EdgeIndex(const std::vector<double>& edges, double v) {
  const auto it = std::lower_bound(edges.begin(), edges.end(), v - StepGeometry::kEdgeTolerance_m);
  return static_cast<int>(it - edges.begin());
}

std::vector<double> MergedEdges(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  std::vector<double> edges;
  for (double v : values)
    if (edges.empty() || v - edges.back() > StepGeometry::kEdgeTolerance_m) edges.push_back(v);
  return edges;
}

}  // namespace

StepGeometry::StepGeometry(std::vector<double> x_edges_m, std::vector<double> y_edges_m, std::vector<double> heights_m)
    : x_edges_m_(std::move(x_edges_m)), y_edges_m_(std::move(y_edges_m)), heights_m_(std::move(heights_m)) {
  LOCO_DEMAND(x_edges_m_.size() >= 2 && y_edges_m_.size() >= 2, "step geometry needs at least one cell");
  for (const auto* edges : {&x_edges_m_, &y_edges_m_}) {
    for (std::size_t k = 1; k < edges->size(); ++k)
      LOCO_DEMAND((*edges)[k] - (*edges)[k - 1] > kEdgeTolerance_m, "step geometry edges must increase");
  }
  LOCO_DEMAND(heights_m_.size() == static_cast<std::size_t>(nx()) * static_cast<std::size_t>(ny()),
              "step geometry has " + std::to_string(heights_m_.size()) + " heights for " + std::to_string(nx()) +
                  " x " + std::to_string(ny()) + " cells");
  LOCO_DEMAND(std::all_of(heights_m_.begin(), heights_m_.end(), [](double h) { return std::isfinite(h); }),
              "non-finite step height");
  const auto [lo, hi] = std::minmax_element(heights_m_.begin(), heights_m_.end());
  min_height_m_ = *lo;
  max_height_m_ = *hi;
}

double StepGeometry::HeightAt(double x_m, double y_m) const {
  return HeightOf(*this, Locate(x_edges_m_, x_m), Locate(y_edges_m_, y_m));
}

std::vector<double> StepGeometry::Sample(const std::vector<double>& xs_m, const std::vector<double>& ys_m) const {
  std::vector<Slot> x_slots, y_slots;
  for (double x : xs_m) x_slots.push_back(Locate(x_edges_m_, x));
  for (double y : ys_m) y_slots.push_back(Locate(y_edges_m_, y));
  std::vector<double> heights;
  heights.reserve(xs_m.size() * ys_m.size());
  for (const Slot& y : y_slots)
    for (const Slot& x : x_slots) heights.push_back(HeightOf(*this, x, y));
  return heights;
}

bool StepGeometry::operator==(const StepGeometry& other) const {
  auto same = [](const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
  };
  return same(x_edges_m_, other.x_edges_m_) && same(y_edges_m_, other.y_edges_m_) && same(heights_m_, other.heights_m_);
}

StepPainter::StepPainter(double x_min_m, double x_max_m, double y_min_m, double y_max_m, double base_height_m)
    : x_min_m_(x_min_m), x_max_m_(x_max_m), y_min_m_(y_min_m), y_max_m_(y_max_m), base_height_m_(base_height_m) {
  LOCO_DEMAND(x_max_m_ > x_min_m_ && y_max_m_ > y_min_m_, "step painter needs a non-empty tile");
}

void StepPainter::Paint(double x0_m, double x1_m, double y0_m, double y1_m, double height_m) {
  const Rect r{std::max(x0_m, x_min_m_), std::min(x1_m, x_max_m_), std::max(y0_m, y_min_m_), std::min(y1_m, y_max_m_),
               height_m};
  if (r.x1 - r.x0 > StepGeometry::kEdgeTolerance_m && r.y1 - r.y0 > StepGeometry::kEdgeTolerance_m) rects_.push_back(r);
}

StepGeometry StepPainter::Build(double vertical_quantum_m) const {
  std::vector<double> xs = {x_min_m_, x_max_m_}, ys = {y_min_m_, y_max_m_};
  for (const Rect& r : rects_) {
    xs.insert(xs.end(), {r.x0, r.x1});
    ys.insert(ys.end(), {r.y0, r.y1});
  }
  std::vector<double> x_edges = MergedEdges(std::move(xs));
  std::vector<double> y_edges = MergedEdges(std::move(ys));
  const std::size_t nx = x_edges.size() - 1;
  std::vector<double> heights(nx * (y_edges.size() - 1), base_height_m_);
  // Each rectangle covers whole cells: its sides are among the edges.
  for (const Rect& r : rects_) {
    const int i0 = EdgeIndex(x_edges, r.x0), i1 = EdgeIndex(x_edges, r.x1);
    const int j0 = EdgeIndex(y_edges, r.y0), j1 = EdgeIndex(y_edges, r.y1);
    for (int j = j0; j < j1; ++j)
      for (int i = i0; i < i1; ++i) heights[static_cast<std::size_t>(j) * nx + i] = r.height;
  }
  for (double& h : heights) h = Quantize(h, vertical_quantum_m);
  return StepGeometry(std::move(x_edges), std::move(y_edges), std::move(heights));
}

}  // namespace locobench::terrains
