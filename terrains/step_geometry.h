// StepGeometry: piecewise-flat terrain (stairs, pyramid stairs, obstacles, stepping stones, gaps, pits) as its exact
// geometry: a rectilinear grid of axis-aligned cells, each of one height. The solid is the union of the prisms
// [x_i, x_i+1] × [y_j, y_j+1] × (−∞, h_ij]: flat treads and tops, vertical risers, no ramps.
//
// This is what sim/ builds Bullet ground from and what Heightfield::HeightAt reads where a terrain has it, so the
// height scan and the metrics see the surface the feet touch.
//
// Edge rule: a point within kEdgeTolerance_m of a cell edge touches the cells on both sides, and HeightAt returns the
// highest of them: the top of the riser, which is what a vertical ray and a foot coming down onto the edge meet.
// Points outside the grid are clamped to its border cells, as Heightfield::HeightAt clamps.
#pragma once

#include <vector>

namespace locobench::terrains {

class StepGeometry {
 public:
  static constexpr double kEdgeTolerance_m = 1e-9;

  // x_edges_m: (nx + 1) strictly increasing cell boundaries along x [m]; likewise y; heights_m: (nx·ny), index j·nx + i
  // for cell [x_i, x_i+1] × [y_j, y_j+1] [m]. Checked always.
  StepGeometry(std::vector<double> x_edges_m, std::vector<double> y_edges_m, std::vector<double> heights_m);

  int nx() const { return static_cast<int>(x_edges_m_.size()) - 1; }
  int ny() const { return static_cast<int>(y_edges_m_.size()) - 1; }
  const std::vector<double>& x_edges_m() const { return x_edges_m_; }
  const std::vector<double>& y_edges_m() const { return y_edges_m_; }
  const std::vector<double>& heights_m() const { return heights_m_; }
  double height(int i, int j) const { return heights_m_[static_cast<std::size_t>(j) * nx() + i]; }

  // Surface height at world (x, y) [m] (edge rule above).
  double HeightAt(double x_m, double y_m) const;
  // HeightAt on the grid xs × ys, index iy·xs.size() + ix: a heightfield's samples, at the cost of one cell look-up
  // per row and column.
  std::vector<double> Sample(const std::vector<double>& xs_m, const std::vector<double>& ys_m) const;

  double min_height_m() const { return min_height_m_; }
  double max_height_m() const { return max_height_m_; }

  bool operator==(const StepGeometry& other) const;

 private:
  std::vector<double> x_edges_m_;
  std::vector<double> y_edges_m_;
  std::vector<double> heights_m_;
  double min_height_m_;
  double max_height_m_;
};

// Builds a StepGeometry the way the legged_gym generators draw: a base height over the tile, then rectangles painted
// in order, each replacing what is under it. Rectangles are clipped to the tile; heights are rounded to the vertical
// quantum at Build, like heightfield samples.
class StepPainter {
 public:
  StepPainter(double x_min_m, double x_max_m, double y_min_m, double y_max_m, double base_height_m);

  void Paint(double x0_m, double x1_m, double y0_m, double y1_m, double height_m);
  StepGeometry Build(double vertical_quantum_m) const;

 private:
  struct Rect {
    double x0, x1, y0, y1, height;
  };
  double x_min_m_, x_max_m_, y_min_m_, y_max_m_;
  double base_height_m_;
  std::vector<Rect> rects_;
};

}  // namespace locobench::terrains
