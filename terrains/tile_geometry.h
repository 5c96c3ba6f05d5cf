// What every generator shares: the tile's size and resolution (TileGeometry), the description of one physical
// parameter (ParamField, used by the registry to set and check parameters by name), and TileGridBuilder, the
// sample grid of one tile centred on the origin.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "terrains/heightfield.h"

namespace locobench::terrains {

struct TileGeometry {
  double length_m = 8.0;              // extent along x [m] (legged_gym terrain_length)
  double width_m = 8.0;               // extent along y [m]
  double cell_size_m = 0.1;           // sample spacing [m] (legged_gym horizontal_scale)
  double vertical_quantum_m = 0.005;  // heights are rounded to multiples of this [m] (legged_gym vertical_scale);
                                      // 0 keeps them unrounded
};

// One settable physical parameter: a name as used in suites and on the command line (`--param name=value`),
// a pointer to the field, and its admissible range [min, max] (min exclusive when min_exclusive).
struct ParamField {
  std::string name;
  double* value;
  double min;
  double max;
  bool min_exclusive;
  std::string doc;
  // A horizontal length on the sample grid: a value set by hand must be at least one cell (cell_size_m), as anything
  // shorter cannot be drawn on it (and 1e-300 would ask for 10^300 grid points).
  bool at_least_one_cell = false;
};

// Fields of the geometry itself, settable like any other parameter.
std::vector<ParamField> GeometryFields(TileGeometry& geometry);

// Sample grid of one tile, centred on the origin: sample (ix, iy) at (−L/2 + ix·cell, −W/2 + iy·cell), so a tile of
// L × W metres has round(L/cell) + 1 by round(W/cell) + 1 samples.
class TileGridBuilder {
 public:
  explicit TileGridBuilder(const TileGeometry& geometry);

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  double cell_m() const { return cell_m_; }
  double half_length_m() const { return 0.5 * (nx_ - 1) * cell_m_; }
  double half_width_m() const { return 0.5 * (ny_ - 1) * cell_m_; }
  // Tile-centred position of a sample [m].
  double x(int ix) const { return -half_length_m() + ix * cell_m_; }
  double y(int iy) const { return -half_width_m() + iy * cell_m_; }
  // Distance of a sample from the nearest tile border, computed from indices so that it is an exact multiple of the
  // cell (ring boundaries of pyramids then fall on the same samples on all four sides).
  double BorderDistance(int ix, int iy) const;

  double& h(int ix, int iy) { return heights_m_[static_cast<std::size_t>(iy) * nx_ + ix]; }
  double h(int ix, int iy) const { return heights_m_[static_cast<std::size_t>(iy) * nx_ + ix]; }
  // Sets every sample to f(x, y) [m].
  void Fill(const std::function<double(double x_m, double y_m)>& f);
  void Add(const std::function<double(double x_m, double y_m)>& f);

  // The finished tile, centred on the origin, heights rounded to the vertical quantum.
  Heightfield Build() const;

  // A painter over this tile's extent, for stepped terrains drawn as rectangles.
  StepPainter Painter(double base_height_m) const;
  // The painted geometry (heights rounded to the vertical quantum) sampled at this tile's grid points, carrying the
  // geometry itself (Heightfield::steps).
  Heightfield Build(const StepPainter& painter) const;

 private:
  int nx_;
  int ny_;
  double cell_m_;
  double quantum_m_;
  std::vector<double> heights_m_;
};

// Rounds to the nearest multiple of quantum_m (no-op for quantum_m <= 0).
double Quantize(double value_m, double quantum_m);

}  // namespace locobench::terrains
