#include "terrains/tile_geometry.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace locobench::terrains {

std::vector<ParamField> GeometryFields(TileGeometry& g) {
  return {
      {"length_m", &g.length_m, 0.0, 1000.0, true, "tile extent along x [m]"},
      {"width_m", &g.width_m, 0.0, 1000.0, true, "tile extent along y [m]"},
      {"cell_size_m", &g.cell_size_m, 0.001, 1.0, false, "sample spacing [m]"},
      {"vertical_quantum_m", &g.vertical_quantum_m, 0.0, 0.1, false, "height rounding step [m], 0 = none"},
  };
}

TileGridBuilder::TileGridBuilder(const TileGeometry& g) : cell_m_(g.cell_size_m), quantum_m_(g.vertical_quantum_m) {
  LOCO_DEMAND(g.cell_size_m > 0.0 && g.length_m > 0.0 && g.width_m > 0.0, "tile geometry must be positive");
  nx_ = std::max(2, static_cast<int>(std::lround(g.length_m / g.cell_size_m)) + 1);
  ny_ = std::max(2, static_cast<int>(std::lround(g.width_m / g.cell_size_m)) + 1);
  heights_m_.assign(static_cast<std::size_t>(nx_) * ny_, 0.0);
}

double TileGridBuilder::BorderDistance(int ix, int iy) const {
  const int cells = std::min(std::min(ix, nx_ - 1 - ix), std::min(iy, ny_ - 1 - iy));
  return cells * cell_m_;
}

void TileGridBuilder::Fill(const std::function<double(double, double)>& f) {
  for (int iy = 0; iy < ny_; ++iy)
    for (int ix = 0; ix < nx_; ++ix) h(ix, iy) = f(x(ix), y(iy));
}

void TileGridBuilder::Add(const std::function<double(double, double)>& f) {
  for (int iy = 0; iy < ny_; ++iy)
    for (int ix = 0; ix < nx_; ++ix) h(ix, iy) += f(x(ix), y(iy));
}

Heightfield TileGridBuilder::Build() const {
  std::vector<double> heights = heights_m_;
  for (double& value : heights) value = Quantize(value, quantum_m_);
  return Heightfield(nx_, ny_, cell_m_, Eigen::Vector2d(-half_length_m(), -half_width_m()), std::move(heights));
}

StepPainter TileGridBuilder::Painter(double base_height_m) const {
  return StepPainter(-half_length_m(), half_length_m(), -half_width_m(), half_width_m(), base_height_m);
}

Heightfield TileGridBuilder::Build(const StepPainter& painter) const {
  auto steps = std::make_shared<const StepGeometry>(painter.Build(quantum_m_));
  std::vector<double> xs(static_cast<std::size_t>(nx_)), ys(static_cast<std::size_t>(ny_));
  for (int ix = 0; ix < nx_; ++ix) xs[static_cast<std::size_t>(ix)] = x(ix);
  for (int iy = 0; iy < ny_; ++iy) ys[static_cast<std::size_t>(iy)] = y(iy);
  std::vector<double> heights = steps->Sample(xs, ys);
  return Heightfield(nx_, ny_, cell_m_, Eigen::Vector2d(-half_length_m(), -half_width_m()), std::move(heights),
                     std::move(steps));
}

double Quantize(double value_m, double quantum_m) {
  if (quantum_m <= 0.0) return value_m;
  // +0.0 turns a rounded −0 into +0 so that byte comparisons of equal terrains agree.
  return static_cast<double>(std::llround(value_m / quantum_m)) * quantum_m + 0.0;
}

}  // namespace locobench::terrains
